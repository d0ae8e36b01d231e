#include <normgen/render/mesh.hpp>

#include <cmath>

namespace normgen::render {

namespace {
ref::Vec3 face_cross(const Mesh& mesh, int a, int b, int c) {  // twice the area, along the face normal
    const ref::Vec3 pa = mesh.vertices[a].position;
    return ref::cross(mesh.vertices[b].position - pa, mesh.vertices[c].position - pa);
}
}  // namespace

void Mesh::add_triangle(int a, int b, int c) {
    const ref::Vec3 face = face_cross(*this, a, b, c);
    if (!(ref::norm(face) > 1e-14)) return;
    const ref::Vec3 normals = vertices[a].normal + vertices[b].normal + vertices[c].normal;
    if (ref::dot(face, normals) < 0) triangles.push_back({a, c, b});
    else triangles.push_back({a, b, c});
}

Mesh tessellate(const SurfaceOfRevolution& surface, int u_segments, int s_segments) {
    Mesh mesh;
    const auto index = [&](int i, int j) { return j * (u_segments + 1) + i; };
    for (int j = 0; j <= s_segments; ++j) {
        const double s = surface.s_begin() + (surface.s_end() - surface.s_begin()) * j / s_segments;
        for (int i = 0; i <= u_segments; ++i) {
            const double u = 2 * M_PI * i / u_segments;
            mesh.vertices.push_back({surface.position(u, s), surface.normal(u, s), u, s});
        }
    }
    for (int j = 0; j < s_segments; ++j)
        for (int i = 0; i < u_segments; ++i) {
            mesh.add_triangle(index(i, j), index(i + 1, j), index(i + 1, j + 1));
            mesh.add_triangle(index(i, j), index(i + 1, j + 1), index(i, j + 1));
        }
    return mesh;
}

void average_face_normals(Mesh& mesh) {
    std::vector<ref::Vec3> sum(mesh.vertices.size());
    for (const auto& t : mesh.triangles) {
        const ref::Vec3 face = face_cross(mesh, t[0], t[1], t[2]);
        for (const int v : t) sum[v] = sum[v] + face;
    }
    for (std::size_t v = 0; v < sum.size(); ++v) mesh.vertices[v].normal = (1.0 / ref::norm(sum[v])) * sum[v];
}

}  // namespace normgen::render
