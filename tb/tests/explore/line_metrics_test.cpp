// The accuracy metrics on cases whose values follow by hand, and against ref::measure_error.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <normgen/explore/form.hpp>
#include <normgen/explore/line_metrics.hpp>
#include <normgen/ref/reference_line.hpp>

using namespace normgen;
using namespace normgen::explore;

namespace {
constexpr double deg = 180.0 / M_PI;

// N_A = N_B = +z: the ideal is exactly (0, 0, 1) at every pixel.
ref::LineSetup constant_line(long long pixels) {
    return patent_setup({0, 0, 1}, {0, 0, 1}, pixels, ref::ArithConfig{});
}

ref::code_t one(int frac_bits) { return ref::code_t{1} << frac_bits; }
}  // namespace

TEST(LineMetrics, HandComputedLine) {
    // W = 10: frac 8, one LSB = 1/256.
    const int f = 8;
    const double lsb = 1.0 / 256;
    const ref::LineSetup s = constant_line(4);
    const IdealLine ideal(s);
    LineMetrics m(ideal, f, /*threshold_shade8=*/255 * 2 * lsb);
    m.add(0, {0, 0, one(f)}, false);      // exact
    m.add(1, {1, 0, one(f)}, false);      // 1 LSB off in x
    m.add(2, {0, 3, one(f)}, true);       // 3 LSB off in y, flagged
    m.add(3, {0, 0, one(f) - 2}, false);  // 2 LSB short: no angle
    const LineSummary r = m.summary();
    EXPECT_EQ(r.pixels, 4);
    EXPECT_DOUBLE_EQ(r.max_err_lsb, 3.0);
    EXPECT_DOUBLE_EQ(r.max_err_shade8_lsb, 255 * 3 * lsb);
    EXPECT_DOUBLE_EQ(r.max_angle_deg, std::atan(3 * lsb) * deg);
    const double a1 = std::atan(lsb), a2 = std::atan(3 * lsb);
    EXPECT_DOUBLE_EQ(r.rms_angle_deg, std::sqrt((a1 * a1 + a2 * a2) / 4) * deg);
    EXPECT_DOUBLE_EQ(r.max_norm_err, 2 * lsb);  // |1 - 2 lsb| beats sqrt(1 + 9 lsb^2) - 1
    EXPECT_EQ(r.first_pixel_over_threshold, 2);  // pixel 3's error equals the threshold: not over
    EXPECT_EQ(r.overflow_count, 1);
}

TEST(LineMetrics, NoPixelOverThresholdGivesMinusOne) {
    const ref::LineSetup s = constant_line(3);
    const IdealLine ideal(s);
    LineMetrics m(ideal, 20, 0.5);
    for (long long t = 0; t < 3; ++t) m.add(t, {5, -5, one(20)}, false);  // 255 * 7 LSB of 2^-20 < 0.5
    EXPECT_EQ(m.summary().first_pixel_over_threshold, -1);
}

TEST(LineMetrics, ZeroNormalIs180Degrees) {
    const ref::LineSetup s = constant_line(3);
    const IdealLine ideal(s);
    LineMetrics m(ideal, 14, 0.5);
    m.add(0, {0, 0, 0}, false);
    EXPECT_DOUBLE_EQ(m.summary().max_angle_deg, 180.0);
    EXPECT_DOUBLE_EQ(m.summary().max_norm_err, 1.0);
}

TEST(LineMetrics, AngleSeriesAgreesWithAtan2AcrossTheSwitchOver) {
    // Pairs of unit vectors at angles from 1e-9 rad to 3 rad, through the s^2 = 0.01 switch.
    std::mt19937_64 rng(3);
    std::normal_distribution<double> g;
    for (int k = 0; k < 20000; ++k) {
        const double angle = std::pow(10.0, -9 + 9.5 * (k % 1000) / 1000.0);
        ref::Vec3 a{g(rng), g(rng), g(rng)};
        a = (1 / ref::norm(a)) * a;
        ref::Vec3 p = ref::cross(a, {g(rng), g(rng), g(rng)});
        p = (1 / ref::norm(p)) * p;
        const ref::Vec3 b = std::cos(angle) * a + std::sin(angle) * p;
        const ref::Vec3 c = ref::cross(a, b);
        const double expected = std::atan2(ref::norm(c), ref::dot(a, b));
        const double got = std::sqrt(angle_squared(ref::dot(c, c), ref::dot(a, b), ref::dot(a, a), ref::dot(b, b)));
        EXPECT_NEAR(got, expected, 4e-15 * expected) << "angle " << angle;
    }
}

TEST(LineMetrics, AgreesWithReferenceMeasureErrorOnARealLine) {
    std::mt19937_64 rng(4);
    for (int w : {10, 16, 24, 40}) {
        ref::ArithConfig a;
        a.width = w;
        const ref::LineSetup s = patent_setup({0.3, -0.4, 0.8}, {-0.5, 0.6, 0.6}, 97, a);
        const IdealLine ideal(s);
        std::vector<PixelTrace> trace;
        LineMetrics m(ideal, a.frac_bits(), 0.5, &trace);
        std::uniform_int_distribution<ref::code_t> noise(-40, 40);
        double max_angle = 0, max_lsb = 0, max_norm = 0;
        for (long long t = 0; t < s.pixels; ++t) {
            auto code = quantize_normal(s.ideal(t), a);
            for (auto& c : code) c += noise(rng);
            m.add(t, code, false);
            const ref::NormalError e = ref::measure_error(code, s.ideal(t), a);
            EXPECT_NEAR(trace.back().angle_deg, e.angle_deg, 1e-12 * e.angle_deg + 1e-300);
            EXPECT_DOUBLE_EQ(trace.back().err_lsb, e.max_lsb);
            EXPECT_NEAR(trace.back().norm_err, e.norm_error, 1e-15);
            max_angle = std::max(max_angle, e.angle_deg);
            max_lsb = std::max(max_lsb, e.max_lsb);
            max_norm = std::max(max_norm, std::fabs(e.norm_error));
        }
        const LineSummary r = m.summary();
        EXPECT_NEAR(r.max_angle_deg, max_angle, 1e-12 * max_angle) << "W=" << w;
        EXPECT_DOUBLE_EQ(r.max_err_lsb, max_lsb) << "W=" << w;
        EXPECT_NEAR(r.max_norm_err, max_norm, 1e-15) << "W=" << w;
    }
}
