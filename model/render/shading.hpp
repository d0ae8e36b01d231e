#pragma once
// Phong's reflection model with one directional light and a viewer at infinity, in 8-bit shade
// units (0..255 as reals). The normal is used as given, not renormalised: that is what the device
// is for, so its length error shows in the shade.
#include <normgen/ref/vec3.hpp>

namespace normgen::render {

struct Phong {
    ref::Vec3 light{-0.45, 0.55, 0.70};  // towards the light, unit after make()
    ref::Vec3 viewer{0, 0, 1};            // towards the viewer
    double ambient = 0.1, diffuse = 0.6, specular = 0.3;  // sum 1: a lit highlight is 255
    double exponent = 20;

    // I = 255 clamp(ambient + diffuse max(0, N.L) + specular max(0, R.V)^exponent), R = 2 (N.L) N - L;
    // no highlight where N.L <= 0.
    double shade8(ref::Vec3 normal) const;
};

Phong make_phong(double exponent);  // the default light and viewer, normalised

}  // namespace normgen::render
