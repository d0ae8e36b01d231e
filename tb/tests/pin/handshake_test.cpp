// The Fig. 5 steps as the handshake checker measures them.
#include <gtest/gtest.h>

#include "tests/support/pin_harness.hpp"

using namespace normgen;
using sc_core::SC_NS;
using sc_core::sc_time;

TEST(Handshake, EveryFigure5StepAtTheClock) {
    const DeviceConfig c = DeviceConfig::preset("corrected");
    std::vector<tb::LineJob> jobs;
    for (long long n = 3; n <= 12; ++n) jobs.push_back(test::line_job(c, {0, 0, 1}, {0.6, 0.8, 0}, n));
    const test::PinRun run = test::run_pin(c, jobs);
    ASSERT_EQ(run.result.errors, 0);
    const auto& f = run.checker().figures();
    // corrected: exactly n - 2 strobes
    ASSERT_EQ(f.strobes_per_line.size(), 10u);
    for (long long n = 3; n <= 12; ++n) EXPECT_EQ(f.strobes_per_line[n - 3], n - 2);
    // strobes: one per clock, high for half a period (AND 42 of 35 and the clock)
    EXPECT_EQ(*f.strobe_period.min, sc_time(100, SC_NS));
    EXPECT_EQ(*f.strobe_period.max, sc_time(100, SC_NS));
    EXPECT_EQ(*f.strobe_width.min, sc_time(50, SC_NS));
    EXPECT_EQ(*f.strobe_width.max, sc_time(50, SC_NS));
    // 35 falls on the falling clock edge that ends the last strobe
    EXPECT_EQ(*f.last_strobe_to_idle.min, sc_time(50, SC_NS));
    EXPECT_EQ(*f.last_strobe_to_idle.max, sc_time(50, SC_NS));
    // 35 rises on the first falling clock edge after flip-flop 39 set: within one period of the
    // Start pulse's rising edge (10 ns after it began)
    EXPECT_GT(*f.start_to_busy.min, sc_time(10, SC_NS));
    EXPECT_LE(*f.start_to_busy.max, sc_time(110, SC_NS));
    EXPECT_EQ(run.checker().errors().count(), 0);
}

TEST(Handshake, ResetMidLineThenACleanLine) {
    const DeviceConfig c = DeviceConfig::preset("corrected");
    tb::LineJob aborted = test::line_job(c, {0, 0, 1}, {1, 0, 0}, 40);
    aborted.misuse = tb::Misuse::reset_mid_line;
    aborted.after_strobes = 7;
    const tb::LineJob clean = test::line_job(c, {0, 1, 0}, {0, 0.6, 0.8}, 25);
    const test::PinRun run = test::run_pin(c, {aborted, clean});
    EXPECT_EQ(run.result.errors, 0);
    const auto& f = run.checker().figures();
    ASSERT_EQ(f.strobes_per_line.size(), 2u);
    EXPECT_GE(f.strobes_per_line[0], 7);
    EXPECT_LE(f.strobes_per_line[0], 8);  // the reset pulse may land after the next strobe began
    EXPECT_EQ(f.strobes_per_line[1], 23);
    EXPECT_EQ(run.scoreboard().summary().mismatches, 0);
}

TEST(Handshake, ClockPeriodIsConfigurable) {
    tb::TestbenchOptions o;
    o.config = DeviceConfig::preset("corrected");
    o.clock_period = sc_time(37, SC_NS);
    const test::PinRun run = test::run_pin(o, {test::line_job(o.config, {0, 0, 1}, {1, 0, 0}, 20)});
    EXPECT_EQ(run.result.errors, 0);
    EXPECT_EQ(*run.checker().figures().strobe_period.min, sc_time(37, SC_NS));
}

TEST(Handshake, LineShorterThanTheStartPulseOnAFastClock) {
    // At 7.3 ns the whole line (35 up and down again) fits inside the driver's 10 ns pulse + hold.
    tb::TestbenchOptions o;
    o.config = DeviceConfig::preset("corrected");
    o.clock_period = sc_time(7.3, SC_NS);
    std::vector<tb::LineJob> jobs;
    for (long long n : {3LL, 4LL, 3LL, 9LL}) jobs.push_back(test::line_job(o.config, {0, 0, 1}, {1, 0, 0}, n));
    const test::PinRun run = test::run_pin(o, jobs);
    EXPECT_EQ(run.result.errors, 0);
    EXPECT_EQ(run.checker().figures().strobes_per_line, (std::vector<long long>{1, 2, 1, 7}));
}
