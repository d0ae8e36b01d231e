#include <normgen/render/icosphere.hpp>

#include <cmath>
#include <map>
#include <utility>

namespace normgen::render {

namespace {
int add_unit_vertex(Mesh& mesh, ref::Vec3 p) {
    const ref::Vec3 unit = (1.0 / ref::norm(p)) * p;
    mesh.vertices.push_back({unit, unit});  // normal replaced by the face average at the end
    return static_cast<int>(mesh.vertices.size()) - 1;
}

Mesh icosahedron() {
    Mesh mesh;
    const double g = (1 + std::sqrt(5.0)) / 2;
    for (const ref::Vec3 p : {ref::Vec3{-1, g, 0},
                              {1, g, 0},
                              {-1, -g, 0},
                              {1, -g, 0},
                              {0, -1, g},
                              {0, 1, g},
                              {0, -1, -g},
                              {0, 1, -g},
                              {g, 0, -1},
                              {g, 0, 1},
                              {-g, 0, -1},
                              {-g, 0, 1}})
        add_unit_vertex(mesh, p);
    const int faces[20][3] = {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                              {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                              {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
    for (const auto& f : faces) mesh.add_triangle(f[0], f[1], f[2]);
    return mesh;
}

Mesh subdivide(const Mesh& coarse) {
    Mesh fine;
    fine.vertices = coarse.vertices;
    std::map<std::pair<int, int>, int> midpoints;  // an edge's midpoint is shared by its two faces
    const auto midpoint = [&](int a, int b) {
        const auto key = std::minmax(a, b);
        const auto found = midpoints.find(key);
        if (found != midpoints.end()) return found->second;
        const int v = add_unit_vertex(fine, fine.vertices[a].position + fine.vertices[b].position);
        midpoints.emplace(key, v);
        return v;
    };
    for (const auto& t : coarse.triangles) {
        const int ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
        fine.add_triangle(t[0], ab, ca);
        fine.add_triangle(t[1], bc, ab);
        fine.add_triangle(t[2], ca, bc);
        fine.add_triangle(ab, bc, ca);
    }
    return fine;
}
}  // namespace

Mesh make_icosphere(int subdivisions) {
    Mesh mesh = icosahedron();
    for (int i = 0; i < subdivisions; ++i) mesh = subdivide(mesh);
    average_face_normals(mesh);
    return mesh;
}

}  // namespace normgen::render
