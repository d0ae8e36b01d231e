// The procedural surfaces and meshes the renderer draws: analytic normals, tessellation, winding.
#include <gtest/gtest.h>

#include <cmath>

#include <normgen/render/icosphere.hpp>
#include <normgen/ref/input_error.hpp>
#include <normgen/render/scene.hpp>

namespace normgen::render {
namespace {

TEST(Surface, SphereMeshNormalsAreTheAnalyticSphereNormal) {
    const Mesh mesh = tessellate(make_sphere(), 16, 8);
    for (const Vertex& v : mesh.vertices) {
        EXPECT_NEAR(ref::norm(v.position), 1.0, 1e-12);
        EXPECT_LT(ref::norm(v.normal - v.position), 1e-12) << "u " << v.u << " s " << v.s;
    }
}

// The analytic normal is unit and orthogonal to both tangents (central differences), so a wrong
// profile derivative cannot pass.
TEST(Surface, NormalIsUnitAndOrthogonalToTheSurface) {
    constexpr double h = 1e-6;
    for (const auto& surface : {make_sphere(), make_torus(), make_bulb()}) {
        for (int i = 1; i < 20; ++i)
            for (int j = 1; j < 20; ++j) {
                const double u = 2 * M_PI * i / 20;
                const double s = surface.s_begin() + (surface.s_end() - surface.s_begin()) * j / 20;
                const ref::Vec3 n = surface.normal(u, s);
                const ref::Vec3 du = surface.position(u + h, s) - surface.position(u - h, s);
                const ref::Vec3 ds = surface.position(u, s + h) - surface.position(u, s - h);
                EXPECT_NEAR(ref::norm(n), 1.0, 1e-12) << surface.name();
                EXPECT_LT(std::fabs(ref::dot(n, du)) / ref::norm(du), 1e-8)
                    << surface.name() << " u " << u << " s " << s;
                EXPECT_LT(std::fabs(ref::dot(n, ds)) / ref::norm(ds), 1e-8)
                    << surface.name() << " u " << u << " s " << s;
            }
    }
}

// Every triangle is wound counter-clockwise seen from outside: its face normal agrees with the
// analytic normal at its vertices (the rasteriser culls by winding).
TEST(Surface, TrianglesAreWoundOutward) {
    for (const char* name : {"sphere", "torus", "bulb", "icosphere"}) {
        const Scene scene = make_scene(name);
        ASSERT_FALSE(scene.mesh.triangles.empty()) << name;
        for (const auto& t : scene.mesh.triangles) {
            const auto& v = scene.mesh.vertices;
            const ref::Vec3 face = ref::cross(v[t[1]].position - v[t[0]].position, v[t[2]].position - v[t[0]].position);
            for (const int k : t) EXPECT_GT(ref::dot(face, v[k].normal), 0) << name;
        }
    }
}

TEST(Surface, IcosphereHasFaceAveragedNormalsOnTheSphere) {
    for (int subdivisions = 0; subdivisions <= 3; ++subdivisions) {
        const Mesh mesh = make_icosphere(subdivisions);
        EXPECT_EQ(mesh.triangles.size(), 20u << (2 * subdivisions));
        EXPECT_EQ(mesh.vertices.size(), 10u * (1u << (2 * subdivisions)) + 2);  // Euler: V = F/2 + 2
        for (const Vertex& v : mesh.vertices) {
            EXPECT_NEAR(ref::norm(v.position), 1.0, 1e-12);
            EXPECT_NEAR(ref::norm(v.normal), 1.0, 1e-12);
            // Averaged, not analytic: close to the radius but not equal to it.
            EXPECT_LT(ref::angle_degrees(v.normal, v.position), 10.0);
        }
    }
}

TEST(Surface, UnknownNameIsRejected) { EXPECT_THROW(make_scene("cube"), InputError); }

}  // namespace
}  // namespace normgen::render
