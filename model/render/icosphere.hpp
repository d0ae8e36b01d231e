#pragma once
// The unit icosahedron, each face split into four `subdivisions` times with the new vertices
// pushed onto the sphere: a faceted mesh whose smooth normals come from its faces, not from an
// analytic surface (so it has no truth to compare with).
#include <normgen/render/mesh.hpp>

namespace normgen::render {

Mesh make_icosphere(int subdivisions);

}  // namespace normgen::render
