#include <normgen/render/scene.hpp>

#include <normgen/render/icosphere.hpp>
#include <normgen/ref/input_error.hpp>

namespace normgen::render {

const char* const surface_names_help = "sphere, torus, bulb (a surface of revolution), icosphere";

namespace {
// Coarse on purpose: the spans are long and their end normals far apart, as on a real model,
// so interpolation methods differ visibly.
constexpr int icosphere_subdivisions = 2;

Scene tessellated(const SurfaceOfRevolution& surface, int u_segments, int s_segments) {
    return {surface.name(), tessellate(surface, u_segments, s_segments), surface};
}
}  // namespace

Scene make_scene(const std::string& name) {
    if (name == "sphere") return tessellated(make_sphere(), 16, 8);
    if (name == "torus") return tessellated(make_torus(), 24, 12);
    if (name == "bulb") return tessellated(make_bulb(), 16, 10);
    if (name == "icosphere") return {name, make_icosphere(icosphere_subdivisions), std::nullopt};
    throw FieldError({"surface"}, "surface must be one of " + std::string(surface_names_help) + ", got '" + name + "'");
}

}  // namespace normgen::render
