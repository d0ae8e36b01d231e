#include <normgen/render/surface.hpp>

#include <cmath>
#include <utility>

namespace normgen::render {

SurfaceOfRevolution::SurfaceOfRevolution(std::string name, std::function<ProfilePoint(double)> profile, double s_begin,
                                         double s_end)
    : name_(std::move(name)), profile_(std::move(profile)), s_begin_(s_begin), s_end_(s_end) {}

ref::Vec3 SurfaceOfRevolution::position(double u, double s) const {
    const ProfilePoint p = profile_(s);
    return {p.r * std::cos(u), p.h, p.r * std::sin(u)};
}

ref::Vec3 SurfaceOfRevolution::normal(double u, double s) const {
    const ProfilePoint p = profile_(s);
    const double length = std::hypot(p.dr, p.dh);
    return {p.dh * std::cos(u) / length, -p.dr / length, p.dh * std::sin(u) / length};
}

SurfaceOfRevolution make_sphere() {
    return {"sphere", [](double s) { return ProfilePoint{std::sin(s), -std::cos(s), std::cos(s), std::sin(s)}; }, 0,
            M_PI};
}

SurfaceOfRevolution make_torus() {
    constexpr double ring = 0.7, tube = 0.3;
    return {"torus",
            [](double s) {
                return ProfilePoint{ring + tube * std::cos(s), tube * std::sin(s), -tube * std::sin(s),
                                    tube * std::cos(s)};
            },
            0, 2 * M_PI};
}

SurfaceOfRevolution make_bulb() {
    // r = 0.75 sin s (1 - 0.4 cos s), h = -cos s: narrow at the bottom, wide under the top.
    constexpr double scale = 0.75, skew = 0.4;
    return {"bulb",
            [](double s) {
                return ProfilePoint{scale * std::sin(s) * (1 - skew * std::cos(s)), -std::cos(s),
                                    scale * (std::cos(s) - skew * std::cos(2 * s)), std::sin(s)};
            },
            0, M_PI};
}

}  // namespace normgen::render
