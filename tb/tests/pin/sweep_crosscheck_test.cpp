// The sweep's patent form (reference arithmetic, no kernel) against the pin-level SystemC model,
// code for code, on sampled grid points: one configuration per test (one elaboration per process).
#include <gtest/gtest.h>

#include <normgen/explore/form_registry.hpp>
#include "tests/support/pin_harness.hpp"
#include <normgen/explore/sweep.hpp>

using namespace normgen;

namespace {
void expect_sweep_equals_pin(int width, int cos_width, ref::Rounding rounding, int carry_in, unsigned seed) {
    DeviceConfig config = test::config_with("corrected", width, cos_width, rounding);
    config.arith.carry_in = carry_in;
    std::vector<explore::LinePoint> lines;
    for (long long n : {3LL, 17LL, 256LL, 1000LL}) {
        for (double psi : {0.0, 1.0, 90.0, 170.0})
            lines.push_back({n, psi, std::nullopt, explore::psi_line_start(), explore::psi_line_end(psi)});
        for (unsigned k = 0; k < 3; ++k) {
            const auto [na, nb] = explore::random_pair(seed + k);
            lines.push_back({n, 0.0, seed + k, na, nb});
        }
    }
    std::vector<tb::LineJob> jobs;
    for (const auto& line : lines) jobs.push_back(test::line_job(config, line.na, line.nb, line.pixels));
    const test::PinRun run = test::run_pin(config, jobs);
    ASSERT_EQ(run.result.errors, 0);
    const auto& records = run.scoreboard().records();
    ASSERT_EQ(records.size(), lines.size());

    const auto form = explore::make_form("patent");
    long long compared = 0;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const ref::LineSetup setup = explore::line_setup(lines[i]);
        const explore::IdealLine ideal(setup);
        const auto swept = explore::run_point({setup, ideal}, {form.get(), config.arith}, 0.5, true).trace;
        const auto& rows = records[i].rows;
        ASSERT_EQ(rows.size(), swept.size()) << "line " << i;
        for (std::size_t t = 0; t < rows.size(); ++t, ++compared)
            ASSERT_EQ(rows[t].code, swept[t].code) << "line " << i << " t=" << t;
    }
    EXPECT_EQ(compared, 7 * (3 + 17 + 256 + 1000));  // every pixel of every line
}
}  // namespace

TEST(SweepCrossCheck, PinModelEqualsSweepW16C16Truncate) {
    expect_sweep_equals_pin(16, 16, ref::Rounding::truncate, 1, 100);
}
TEST(SweepCrossCheck, PinModelEqualsSweepW24C28Nearest) {
    expect_sweep_equals_pin(24, 28, ref::Rounding::nearest, 1, 200);
}
TEST(SweepCrossCheck, PinModelEqualsSweepLiteralCarryW20) {
    expect_sweep_equals_pin(20, 18, ref::Rounding::truncate, 0, 300);
}
