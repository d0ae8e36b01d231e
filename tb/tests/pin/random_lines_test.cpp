// Seeded random lines through the pin-level model: every normal bit-exact with the reference,
// every handshake as expected, lines back to back without reset.
#include <gtest/gtest.h>

#include "tests/support/pin_harness.hpp"

using namespace normgen;
using normgen::ref::Rounding;

namespace {
void expect_clean_run(const DeviceConfig& config, unsigned seed, int lines, long long min_n, long long max_n) {
    const auto jobs = test::random_lines(config, seed, lines, min_n, max_n);
    long long expected_normals = 0;
    for (const auto& j : jobs) expected_normals += j.expected_strobes;
    const test::PinRun run = test::run_pin(config, jobs);
    EXPECT_TRUE(run.result.finished);
    EXPECT_EQ(run.result.errors, 0);
    const auto& s = run.scoreboard().summary();
    EXPECT_EQ(s.lines, lines);
    EXPECT_EQ(s.normals, expected_normals);
    EXPECT_EQ(s.mismatches, 0);
    const auto& per_line = run.checker().figures().strobes_per_line;
    ASSERT_EQ(per_line.size(), jobs.size());
    for (std::size_t i = 0; i < jobs.size(); ++i) EXPECT_EQ(per_line[i], jobs[i].setup.pixels - 2) << "line " << i;
}

// One seeded run of the corrected device: widths, rounding, carry-in, and `lines` lines of 3 to
// `max_pixels` pixels.
struct CleanRun {
    const char* name;
    int width, cos_width;
    Rounding rounding;
    int carry_in;  // 0: the patent's literal arithmetic on a working control unit
    unsigned seed;
    int lines;
    long long max_pixels;
};

class RandomLines : public ::testing::TestWithParam<CleanRun> {};

std::string name_of(const ::testing::TestParamInfo<CleanRun>& info) { return info.param.name; }
}  // namespace

TEST_P(RandomLines, BitExactWithEveryHandshake) {
    const CleanRun& r = GetParam();
    DeviceConfig config = test::config_with("corrected", r.width, r.cos_width, r.rounding);
    config.arith.carry_in = r.carry_in;
    expect_clean_run(config, r.seed, r.lines, 3, r.max_pixels);
}

// W = C = 6 overflows on most lines: the scoreboard still matches the wrapped codes. Carry-in 0
// with a working control unit and counter loaded with n-3 is the patent's arithmetic.
INSTANTIATE_TEST_SUITE_P(Corrected, RandomLines,
                         ::testing::Values(CleanRun{"W16C16Truncate", 16, 16, Rounding::truncate, 1, 1, 60, 1024},
                                           CleanRun{"W24C20Nearest", 24, 20, Rounding::nearest, 1, 2, 60, 1024},
                                           CleanRun{"W12C10Truncate", 12, 10, Rounding::truncate, 1, 3, 60, 300},
                                           CleanRun{"WidestFormats", 48, 48, Rounding::nearest, 1, 4, 30, 1024},
                                           CleanRun{"NarrowestFormatsWrap", 6, 6, Rounding::truncate, 1, 5, 40, 64},
                                           CleanRun{"LiteralArithmetic", 16, 16, Rounding::truncate, 0, 6, 60, 1024}),
                         name_of);

// Larger randomized runs, label "regression" (ctest --preset regression).
INSTANTIATE_TEST_SUITE_P(Regression, RandomLines,
                         ::testing::Values(CleanRun{"ManyWidthsW18C22", 18, 22, Rounding::nearest, 1, 11, 3000, 1024},
                                           CleanRun{"TruncateW32", 32, 32, Rounding::truncate, 1, 12, 3000, 1024},
                                           CleanRun{"LiteralArithmeticW20", 20, 20, Rounding::truncate, 0, 13, 3000,
                                                    1024}),
                         name_of);
