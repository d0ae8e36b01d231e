#include <normgen/render/slerp.hpp>

#include <cmath>

#include <normgen/ref/line_setup.hpp>

namespace normgen::render {

bool nearly_antiparallel(ref::Vec3 a, ref::Vec3 b) {
    return std::atan2(ref::norm(ref::cross(a, b)), ref::dot(a, b)) > M_PI - ref::antiparallel_limit_rad;
}

ref::Vec3 slerp(ref::Vec3 a, ref::Vec3 b, double f) {
    // The same construction as the line set-up: b's part orthogonal to a gives the plane.
    const double d = ref::dot(a, b);
    const ref::Vec3 orthogonal = b - d * a;
    const double sin_psi = ref::norm(orthogonal);
    if (sin_psi < ref::parallel_limit) return a;
    const double angle = f * std::atan2(sin_psi, d);
    return std::cos(angle) * a + (std::sin(angle) / sin_psi) * orthogonal;
}

ref::Vec3 unit(ref::Vec3 v) { return (1.0 / ref::norm(v)) * v; }

}  // namespace normgen::render
