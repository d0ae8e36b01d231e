// The external set-up unit: edge cases each with an error or a defined result.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <normgen/ref/input_error.hpp>
#include <normgen/ref/reference_line.hpp>

using namespace normgen;
using namespace normgen::ref;

namespace {
DeviceConfig cfg() { return DeviceConfig::preset("corrected"); }

// The model names the fields of its structures (a library user has no options); the message
// starts with the first of them.
void expect_error(Vec3 na, Vec3 nb, long long n, const std::string& fragment, const DeviceConfig& c = cfg()) {
    try {
        setup_line(na, nb, n, c);
        FAIL() << "no error for " << fragment;
    } catch (const FieldError& e) {
        EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
        ASSERT_FALSE(e.fields().empty());
        EXPECT_EQ(std::string(e.what()).rfind(e.fields().front(), 0), 0u) << e.what();
        EXPECT_EQ(std::string(e.what()).find("--"), std::string::npos) << e.what();
    }
}
}  // namespace

TEST(LineSetup, RejectsZeroNanAndInfiniteVectors) {
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    expect_error({0, 0, 0}, {0, 0, 1}, 8, "na must be a non-zero");
    expect_error({0, 0, 1}, {0, 0, 0}, 8, "nb must be a non-zero");
    expect_error({nan, 0, 1}, {0, 0, 1}, 8, "na must be finite");
    expect_error({0, 0, 1}, {0, inf, 1}, 8, "nb must be finite");
}

TEST(LineSetup, TinyAndHugeVectorsAreScaledBeforeNormalising) {
    // Their squares under- or overflow; a power-of-two scale first keeps the direction.
    for (const Vec3 v : {Vec3{1e-320, 0, 0}, Vec3{1e-200, 1e-200, 1e-200}, Vec3{1e308, 1e308, 1e308}}) {
        const LineSetup s = setup_line(v, {0, 0, 1}, 8, cfg());
        const LineSetup unit =
            setup_line({v.x > 0 ? 1.0 : 0.0, v.y > 0 ? 1.0 : 0.0, v.z > 0 ? 1.0 : 0.0}, {0, 0, 1}, 8, cfg());
        EXPECT_NEAR(s.na.x, unit.na.x, 1e-15);
        EXPECT_NEAR(s.na.y, unit.na.y, 1e-15);
        EXPECT_NEAR(s.na.z, unit.na.z, 1e-15);
        EXPECT_TRUE(s.na_was_normalised);
    }
}

TEST(LineSetup, NormalisesNonUnitInputsAndSaysSo) {
    const LineSetup s = setup_line({0, 0, 2}, {0, 1, 0}, 8, cfg());
    EXPECT_TRUE(s.na_was_normalised);
    EXPECT_FALSE(s.nb_was_normalised);
    EXPECT_DOUBLE_EQ(s.na.z, 1.0);
    EXPECT_NEAR(s.psi, M_PI / 2, 1e-15);
}

TEST(LineSetup, ParallelInputsGiveAConstantExactLine) {
    const DeviceConfig c = cfg();
    const LineSetup s = setup_line({0.6, 0, 0.8}, {0.6, 0, 0.8}, 100, c);
    EXPECT_TRUE(s.parallel);
    EXPECT_EQ(s.cos_code, code_t{1} << c.arith.cos_frac_bits());
    for (const auto& normal : reference_line(s, c.arith, 98)) EXPECT_EQ(normal.code, s.n0) << "t=" << normal.t;
}

TEST(LineSetup, UnitAxisParallelLineWrapsTheProductButNotTheNormal) {
    const DeviceConfig c = cfg();
    const LineSetup s = setup_line({1, 0, 0}, {1, 0, 0}, 10, c);
    const auto normals = reference_line(s, c.arith, 8);
    EXPECT_TRUE(normals[0].overflow[0].product);
    EXPECT_FALSE(normals[0].overflow[0].result);
    EXPECT_EQ(normals[7].code[0], code_t{1} << c.arith.frac_bits());
}

TEST(LineSetup, RejectsNearlyAntiparallelButAcceptsJustOutside) {
    expect_error({0, 0, 1}, {0, 0, -1}, 8, "antiparallel");
    expect_error({0, 0, 1}, {1e-7, 0, -1}, 8, "antiparallel");
    EXPECT_NO_THROW(setup_line({0, 0, 1}, {1e-5, 0, -1}, 8, cfg()));
}

TEST(LineSetup, PixelCountLimits) {
    expect_error({0, 0, 1}, {0, 1, 0}, 2, "pixels must be at least 3");
    DeviceConfig small = cfg();
    small.counter_width = 4;  // n - 3 <= 15
    EXPECT_NO_THROW(setup_line({0, 0, 1}, {0, 1, 0}, 18, small));
    expect_error({0, 0, 1}, {0, 1, 0}, 19, "at most 18", small);
    DeviceConfig literal = DeviceConfig::preset("patent");
    literal.counter_width = 4;  // n - 2 <= 15
    expect_error({0, 0, 1}, {0, 1, 0}, 18, "at most 17", literal);
}

// The loads are nearest codes: within half an LSB of the value (the nearest code, ties away
// from zero), and the exact code where the value is representable.
TEST(LineSetup, QuantisesLoadsAndCounter) {
    const DeviceConfig c = cfg();
    const LineSetup s = setup_line({1, 0, 0}, {0, 1, 0}, 11, c);
    EXPECT_EQ(s.counter, 8);                          // corrected loads n - 3
    EXPECT_EQ(DeviceConfig::preset("patent").variant.counter_value(11), 9);
    const int f = c.arith.frac_bits(), fc = c.arith.cos_frac_bits();
    const code_t one = code_t{1} << f;
    EXPECT_EQ(s.n0, (std::array<code_t, 3>{one, 0, 0}));  // exact: 1, 0, 0
    EXPECT_EQ(s.n1[2], 0);
    const double cos_phi = std::cos(M_PI / 20), sin_phi = std::sin(M_PI / 20);
    EXPECT_LE(std::fabs(ldexp(static_cast<double>(s.cos_code), -fc) - cos_phi), 0.5 * c.arith.cos_lsb());
    EXPECT_LE(std::fabs(ldexp(static_cast<double>(s.n1[0]), -f) - cos_phi), 0.5 * c.arith.lsb());
    EXPECT_LE(std::fabs(ldexp(static_cast<double>(s.n1[1]), -f) - sin_phi), 0.5 * c.arith.lsb());
    EXPECT_EQ(s.cos_code, std::llround(ldexp(cos_phi, fc)));
    EXPECT_EQ(s.n1[0], std::llround(ldexp(cos_phi, f)));
    EXPECT_EQ(s.n1[1], std::llround(ldexp(sin_phi, f)));
}

// Representable values load exactly: phi = 60 degrees (cos 0.5, N(1) = (0.5, sqrt(3)/2, 0) for
// psi = 120 and n = 3), and psi = 0 (cos 1.0, N(1) = N(0)), at W = C = 6, 24 and 48.
TEST(LineSetup, RepresentableValuesLoadExactCodes) {
    for (int w : {6, 24, 48}) {
        DeviceConfig c = cfg();
        c.arith.width = c.arith.cos_width = w;
        const int f = c.arith.frac_bits(), fc = c.arith.cos_frac_bits();
        const LineSetup s = setup_line({1, 0, 0}, {-0.5, std::sqrt(3.0) / 2, 0}, 3, c);
        EXPECT_EQ(s.cos_code, code_t{1} << (fc - 1)) << "W=" << w;  // 0.5
        EXPECT_EQ(s.n1[0], code_t{1} << (f - 1)) << "W=" << w;      // 0.5
        EXPECT_EQ(s.n1[2], 0) << "W=" << w;
        EXPECT_LE(std::fabs(ldexp(static_cast<double>(s.n1[1]), -f) - std::sqrt(3.0) / 2), 0.5 * c.arith.lsb());
        const LineSetup p = setup_line({0, 0.6, 0.8}, {0, 0.6, 0.8}, 40, c);
        EXPECT_EQ(p.cos_code, code_t{1} << fc) << "W=" << w;  // 1.0
        EXPECT_EQ(p.n1, p.n0) << "W=" << w;
        EXPECT_EQ(p.n0[0], 0);
        EXPECT_EQ(p.n0[1], std::llround(ldexp(0.6, f))) << "W=" << w;
        EXPECT_EQ(p.n0[2], std::llround(ldexp(0.8, f))) << "W=" << w;
    }
}

TEST(LineSetup, WidthsAtBothEndsOfTheRange) {
    for (int w : {6, 48}) {
        DeviceConfig c = cfg();
        c.arith.width = c.arith.cos_width = w;
        c.arith.rounding = Rounding::nearest;
        const LineSetup s = setup_line({1, 0, 0}, {0, 0.6, 0.8}, 64, c);
        double worst = 0;
        for (const auto& normal : reference_line(s, c.arith, 62))
            worst = std::max(worst, measure_error(normal.code, s.ideal(normal.t), c.arith).angle_deg);
        if (w == 48) {
            EXPECT_LT(worst, 1e-8);
        } else {
            EXPECT_GT(worst, 1.0);  // 4 fraction bits cannot keep a line of 64 on track
        }
    }
    DeviceConfig bad = cfg();
    bad.arith.width = 5;
    expect_error({0, 0, 1}, {0, 1, 0}, 8, "width must be in [6, 48], got 5", bad);
    bad.arith.width = 16;
    bad.arith.cos_width = 49;
    expect_error({0, 0, 1}, {0, 1, 0}, 8, "cos_width must be in [6, 48], got 49", bad);
}

TEST(Vec3Parse, ClearErrors) {
    EXPECT_NO_THROW(parse_vec3("1,-2.5,3e-2", "--na"));
    for (const char* bad : {"", "1,2", "1,2,3,4", "a,b,c", "1,,3", "1,2,nan", "1,inf,2", "1,2,3x", "1e999,0,0"})
        EXPECT_THROW(parse_vec3(bad, "--na"), InputError) << bad;
}
