#include <normgen/ref/line_setup.hpp>

#include <algorithm>
#include <cmath>

#include <normgen/ref/input_error.hpp>

namespace normgen::ref {

namespace {
Vec3 unit(Vec3 v, const char* field, bool& was_normalised) {
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
        throw FieldError({field}, std::string(field) + " must be finite");
    const double largest = std::max({std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
    if (!(largest > 0)) throw FieldError({field}, std::string(field) + " must be a non-zero vector of finite length");
    // Scaled by a power of two first (exact), so the squares of 1e-200 or 1e308 neither under-
    // nor overflow; for every other vector the result is bit for bit the unscaled one.
    const int exponent = std::ilogb(largest);
    const Vec3 scaled{std::scalbn(v.x, -exponent), std::scalbn(v.y, -exponent), std::scalbn(v.z, -exponent)};
    const double length = norm(scaled);
    was_normalised = std::fabs(std::scalbn(length, exponent) - 1.0) > 1e-12;
    return (1.0 / length) * scaled;
}

std::array<code_t, 3> quantize_normal(Vec3 v, const ArithConfig& a) {
    std::array<code_t, 3> codes{};
    for (int i = 0; i < 3; ++i) codes[i] = quantize(component(v, i), a.frac_bits(), a.min_code(), a.max_code());
    return codes;
}
}  // namespace

Vec3 LineSetup::ideal(long long t) const {
    if (parallel) return na;
    const double angle = static_cast<double>(t) * phi;
    return std::cos(angle) * na + std::sin(angle) * nk;
}

LineSetup setup_line(Vec3 na, Vec3 nb, long long pixels, const DeviceConfig& config) {
    config.validate();
    if (pixels < 3)
        throw FieldError({"pixels"},
                         "pixels must be at least 3 (the device emits N(2) onwards), got " + std::to_string(pixels));
    if (pixels > config.max_pixels())
        throw FieldError({"pixels"}, "pixels must be at most " + std::to_string(config.max_pixels()) + " for a " +
                                         std::to_string(config.counter_width) + "-bit counter 14, got " +
                                         std::to_string(pixels));
    LineSetup s;
    s.pixels = pixels;
    s.na = unit(na, "na", s.na_was_normalised);
    s.nb = unit(nb, "nb", s.nb_was_normalised);
    const double d = dot(s.na, s.nb);
    const Vec3 orthogonal = s.nb - d * s.na;
    const double sin_psi = norm(orthogonal);
    s.psi = std::atan2(sin_psi, d);
    if (s.psi > M_PI - antiparallel_limit_rad)
        throw FieldError({"na", "nb"},
                         "na and nb are antiparallel (angle within 1e-6 rad of 180 degrees): the plane of "
                         "interpolation is undefined; split the line or perturb a normal");
    s.parallel = sin_psi < parallel_limit;
    if (s.parallel) s.psi = 0;
    s.nk = s.parallel ? Vec3{} : (1.0 / sin_psi) * orthogonal;
    s.phi = s.psi / static_cast<double>(pixels - 1);

    const ArithConfig& a = config.arith;
    s.n0 = quantize_normal(s.na, a);
    s.n1 = quantize_normal(s.ideal(1), a);
    s.cos_code = quantize(std::cos(s.phi), a.cos_frac_bits(), 0, a.cos_max_code());
    s.counter = config.variant.counter_value(pixels);
    return s;
}

}  // namespace normgen::ref
