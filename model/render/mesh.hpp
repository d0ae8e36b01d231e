#pragma once
// A triangle mesh with one unit normal per vertex, as a renderer receives it. Vertices of
// tessellated surfaces also keep their surface parameters (u, s), so the analytic normal can be
// evaluated at any point of a triangle.
#include <array>
#include <vector>

#include <normgen/render/surface.hpp>

namespace normgen::render {

struct Vertex {
    ref::Vec3 position;
    ref::Vec3 normal;  // unit
    double u = 0, s = 0;
};

struct Mesh {
    std::vector<Vertex> vertices;
    std::vector<std::array<int, 3>> triangles;  // counter-clockwise seen from outside

    // Appends triangle (a, b, c), wound so that its face normal agrees with its vertex normals;
    // a triangle of zero area (a collapsed quad at a pole) is dropped.
    void add_triangle(int a, int b, int c);
};

// A (u_segments x s_segments) grid of quads over the surface's parameters, two triangles each;
// vertex normals are the analytic ones.
Mesh tessellate(const SurfaceOfRevolution& surface, int u_segments, int s_segments);

// Area-weighted mean of the face normals around each vertex: the smooth normals a modelling tool
// gives a faceted mesh.
void average_face_normals(Mesh& mesh);

}  // namespace normgen::render
