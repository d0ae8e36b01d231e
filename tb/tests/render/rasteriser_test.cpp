// The rasteriser: coverage, the error map at generous and narrow widths, degenerate triangles.
#include <gtest/gtest.h>

#include <cmath>

#include <normgen/explore/form_registry.hpp>
#include <normgen/render/rasteriser.hpp>
#include <normgen/render/render_summary.hpp>

namespace normgen::render {
namespace {

RenderImage render(const Scene& scene, int size, const ref::ArithConfig& arith, const char* form = "patent") {
    return rasterise(scene, size, make_phong(20), SpanDevice(explore::make_form(form), arith));
}

// A convex object's front faces do not overlap on screen, so with a correct fill rule every drawn
// pixel is covered exactly once: no gaps between triangles and no pixel drawn twice.
TEST(Rasteriser, ConvexObjectIsCoveredOnceWithoutGaps) {
    for (const char* name : {"sphere", "icosphere"}) {
        const RenderImage image = render(make_scene(name), 96, {24, 24, ref::Rounding::nearest, 1});
        const RenderSummary summary = summarize(image);
        EXPECT_EQ(image.stats.pixels_drawn, summary.covered_pixels) << name;
        // The silhouette is a polygon inscribed in the circle filling 90 % of the image.
        const double circle = M_PI * std::pow(0.45 * 96, 2);
        EXPECT_GT(summary.covered_pixels, 0.9 * circle) << name;
        EXPECT_LT(summary.covered_pixels, 1.01 * circle) << name;
        // Interior rows have no holes: a row's covered pixels are contiguous on a convex object.
        for (int y = 0; y < image.size; ++y) {
            int first = -1, last = -1, count = 0;
            for (int x = 0; x < image.size; ++x)
                if (image.at(x, y).covered) {
                    if (first < 0) first = x;
                    last = x;
                    ++count;
                }
            if (count > 0) {
                EXPECT_EQ(count, last - first + 1) << name << " row " << y;
            }
        }
    }
}

// docs/render.md: at W = 32, C = 40 the device image is within 0.5 shade LSB of exact slerp everywhere.
TEST(Rasteriser, GenerousWidthsAreWithinHalfAShadeLsb) {
    for (const char* name : {"sphere", "torus", "bulb", "icosphere"}) {
        const RenderSummary summary = summarize(render(make_scene(name), 128, {32, 40, ref::Rounding::nearest, 1}));
        EXPECT_GT(summary.covered_pixels, 1000) << name;
        EXPECT_LT(summary.device_vs_exact.max, 0.5) << name;
    }
}

// The error map at W = C = 16 is where the recurrence puts it: the first two pixels of a span
// are loaded, so within the set-up quantisation; later pixels go beyond it and reach visible
// errors (more than half a shade LSB).
TEST(Rasteriser, NarrowWidthErrorsGrowAlongTheSpans) {
    const ref::ArithConfig arith{16, 16, ref::Rounding::nearest, 1};
    const RenderImage image = render(make_scene("torus"), 256, arith);
    const double setup_bound = 255 * std::sqrt(3.0) * 0.5 * arith.lsb() * (1 + 1e-9);
    double worst_loaded = 0, worst_recurrence = 0;
    long long worst_recurrence_t = 0;
    for (const PixelSample& p : image.pixels) {
        if (!p.covered) continue;
        if (p.span_t < 2) {
            worst_loaded = std::max(worst_loaded, p.err_normal_shade8);
        } else if (p.err_normal_shade8 > worst_recurrence) {
            worst_recurrence = p.err_normal_shade8;
            worst_recurrence_t = p.span_t;
        }
    }
    EXPECT_LE(worst_loaded, setup_bound);
    EXPECT_GT(worst_recurrence, 0.5);
    EXPECT_GT(worst_recurrence_t, 4) << "the worst error should be far along a span";
    EXPECT_GT(summarize(image).device_vs_exact.max, 0.5);
}

// The truth and the methods: the shades are in 0..255, Gouraud is the worst interpolation on
// every surface with a truth (it misses highlights inside triangles).
TEST(Rasteriser, GouraudIsFurthestFromTheTruth) {
    for (const char* name : {"sphere", "torus", "bulb"}) {
        const RenderImage image = render(make_scene(name), 128, {32, 40, ref::Rounding::nearest, 1});
        const RenderSummary s = summarize(image);
        ASSERT_TRUE(s.has_truth);
        EXPECT_GT(s.gouraud_vs_truth.mean, s.exact_vs_truth.mean) << name;
        EXPECT_GT(s.gouraud_vs_truth.mean, s.linear_renorm_vs_truth.mean) << name;
        for (const PixelSample& p : image.pixels) {
            if (!p.covered) continue;
            for (const double shade : {p.truth, p.exact, p.device, p.linear_renorm, p.gouraud}) {
                EXPECT_GE(shade, 0);
                EXPECT_LE(shade, 255);
            }
        }
    }
}

TEST(Rasteriser, IcosphereHasNoTruth) {
    const RenderImage image = render(make_scene("icosphere"), 32, {24, 24, ref::Rounding::nearest, 1});
    EXPECT_FALSE(summarize(image).has_truth);
}

// A triangle whose vertex normals are antiparallel has no slerp edge: it is counted, not drawn,
// and nothing crashes.
TEST(Rasteriser, AntiparallelVertexNormalsAreLeftOut) {
    Scene scene;
    scene.name = "antiparallel";
    scene.mesh.vertices = {{{-1, -1, 0}, {0, 0, 1}}, {{1, -1, 0}, {0, 0, -1}}, {{0, 1, 0}, {1, 0, 0}}};
    scene.mesh.triangles = {{0, 1, 2}};
    const RenderImage image = render(scene, 32, {24, 24, ref::Rounding::nearest, 1});
    EXPECT_EQ(image.stats.antiparallel_triangles, 1);
    EXPECT_EQ(summarize(image).covered_pixels, 0);
}

}  // namespace
}  // namespace normgen::render
