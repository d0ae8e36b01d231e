// One span through the device: the forms' normals against exact slerp of the span's ends.
#include <gtest/gtest.h>

#include <random>

#include <normgen/explore/form_registry.hpp>
#include <normgen/ref/input_error.hpp>
#include <normgen/ref/reference_line.hpp>
#include <normgen/render/slerp.hpp>
#include <normgen/render/span_device.hpp>

namespace normgen::render {
namespace {

ref::Vec3 random_unit(std::mt19937_64& rng) {
    std::normal_distribution<double> g;
    return unit({g(rng), g(rng), g(rng)});
}

double max_distance(const SpanNormals& s) {
    double worst = 0;
    for (std::size_t t = 0; t < s.exact.size(); ++t) worst = std::max(worst, ref::norm(s.device[t] - s.exact[t]));
    return worst;
}

// At W = C = 48 every form is exact slerp to well under a millionth of a shade LSB, and the
// exact normals are the slerp of the ends at t / (n - 1).
TEST(SpanDevice, WideWidthsEqualExactSlerp) {
    std::mt19937_64 rng(13);
    for (const char* form : {"patent", "reinsch", "restart:16", "slerp"}) {
        const SpanDevice device(explore::make_form(form), {48, 48, ref::Rounding::nearest, 1});
        SpanNormals normals;
        for (const long long n : {3LL, 17LL, 200LL}) {
            const ref::Vec3 na = random_unit(rng), nb = random_unit(rng);
            device.run(na, nb, n, normals);
            ASSERT_EQ(static_cast<long long>(normals.exact.size()), n);
            ASSERT_EQ(static_cast<long long>(normals.device.size()), n);
            for (long long t = 0; t < n; ++t)
                EXPECT_LT(ref::norm(normals.exact[t] - slerp(na, nb, static_cast<double>(t) / (n - 1))), 1e-12);
            EXPECT_LT(255 * max_distance(normals), 1e-6) << form << " n " << n;
        }
    }
}

// Narrow widths do differ: the same spans at W = C = 12 are off by more than a shade LSB.
TEST(SpanDevice, NarrowWidthsDiffer) {
    const SpanDevice device(explore::make_form("patent"), {12, 12, ref::Rounding::nearest, 1});
    SpanNormals normals;
    device.run(unit({0.2, -0.3, 0.9}), unit({0.7, 0.6, 0.1}), 100, normals);
    EXPECT_GT(255 * max_distance(normals), 1.0);
}

TEST(SpanDevice, ShortSpansAreTheQuantisedSetUpNormals) {
    const ref::ArithConfig arith{10, 10, ref::Rounding::nearest, 1};
    const SpanDevice device(explore::make_form("patent"), arith);
    const ref::Vec3 na = unit({0.3, 0.4, 0.8}), nb = unit({-0.2, 0.5, 0.7});
    SpanNormals normals;
    device.run(na, na, 1, normals);
    ASSERT_EQ(normals.device.size(), 1u);
    EXPECT_LT(ref::norm(normals.exact[0] - na), 1e-15);
    device.run(na, nb, 2, normals);
    ASSERT_EQ(normals.device.size(), 2u);
    EXPECT_LT(ref::norm(normals.exact[1] - nb), 1e-15);
    for (int t = 0; t < 2; ++t) {
        const ref::Vec3 expected = ref::decode_normal(explore::quantize_normal(normals.exact[t], arith), arith);
        EXPECT_EQ(ref::norm(normals.device[t] - expected), 0.0);
        EXPECT_LE(ref::norm(normals.device[t] - normals.exact[t]), std::sqrt(3.0) * 0.5 * arith.lsb() * (1 + 1e-12));
    }
}

TEST(SpanDevice, RejectsAnInvalidWidth) {
    EXPECT_THROW(SpanDevice(explore::make_form("patent"), {5, 16, ref::Rounding::nearest, 1}), InputError);
}

}  // namespace
}  // namespace normgen::render
