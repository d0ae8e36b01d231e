#pragma once
// `--surface` names to what the renderer draws: a mesh, and the analytic surface it was
// tessellated from when there is one (the truth).
#include <optional>
#include <string>

#include <normgen/render/mesh.hpp>

namespace normgen::render {

struct Scene {
    std::string name;
    Mesh mesh;
    std::optional<SurfaceOfRevolution> truth;  // empty for the icosphere: a mesh has no analytic normal
};

extern const char* const surface_names_help;  // "sphere, torus, bulb, icosphere"

Scene make_scene(const std::string& name);  // throws FieldError (surface)

}  // namespace normgen::render
