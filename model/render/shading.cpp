#include <normgen/render/shading.hpp>

#include <algorithm>
#include <cmath>

#include <normgen/render/slerp.hpp>

namespace normgen::render {

double Phong::shade8(ref::Vec3 n) const {
    const double n_dot_l = ref::dot(n, light);
    double intensity = ambient;
    if (n_dot_l > 0) {
        const ref::Vec3 reflected = 2 * n_dot_l * n - light;
        intensity += diffuse * n_dot_l + specular * std::pow(std::max(0.0, ref::dot(reflected, viewer)), exponent);
    }
    return 255.0 * std::clamp(intensity, 0.0, 1.0);
}

Phong make_phong(double exponent) {
    Phong phong;
    phong.light = unit(phong.light);
    phong.viewer = unit(phong.viewer);
    phong.exponent = exponent;
    return phong;
}

}  // namespace normgen::render
