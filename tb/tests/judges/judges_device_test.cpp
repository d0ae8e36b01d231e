// The checkers on the pin-level device: the stopped-clock misuse with the timing checker
// attached (its longest strobe period must show the gap), and the register findings of open
// point 10 (the race noted, each outcome the device can give).
#include <gtest/gtest.h>

#include <algorithm>

#include "tests/support/pin_harness.hpp"

using namespace normgen;
using sc_core::SC_NS;
using sc_core::sc_time;
using Kinds = std::map<std::string, long long>;

namespace {

tb::TestbenchOptions with_timing(const DeviceConfig& c, const tb::TimingLimits& limits) {
    tb::TestbenchOptions o;
    o.config = c;
    o.timing_checks = limits;
    return o;
}

long long outcomes(const tb::TimingChecker& t, tb::Op10Outcome outcome) {
    return std::count_if(t.op10().begin(), t.op10().end(),
                         [outcome](const tb::Op10Capture& c) { return c.outcome == outcome; });
}

}  // namespace

TEST(CheckersOnTheDevice, StoppedClockIsAProtocolAndATimingFinding) {
    const DeviceConfig c = DeviceConfig::preset("corrected");
    tb::LineJob job = test::line_job(c, {0, 0, 1}, {1, 0, 0}, 30);
    job.misuse = tb::Misuse::clock_stopped;
    job.after_strobes = 5;
    job.stop_cycles = 6;
    const test::PinRun run = test::run_pin(with_timing(c, tb::TimingLimits::for_zero_delay()), {job});
    const tb::TimingChecker& t = *run.bench->timing_checker();
    EXPECT_EQ(run.bench->protocol_checker().errors().by_kind(), (Kinds{{"clock-stopped", 1}}));
    // The clock stops high: 34 = 35 AND 32 stays high through the stop, one strobe that wide.
    EXPECT_EQ(t.errors().by_kind(), (Kinds{{"strobe-period", 1}, {"strobe-width", 1}}));
    EXPECT_EQ(run.checker().errors().count(), 0);
    EXPECT_EQ(run.scoreboard().summary().mismatches, 0);
    EXPECT_EQ(run.result.errors, 3);
    EXPECT_GE(*t.record().strobe_width.max, 6.0 * sc_time(100, SC_NS));
    // The gap: at least the six stopped periods between two strobes.
    EXPECT_GE(*run.checker().figures().strobe_period.max, 6.0 * sc_time(100, SC_NS));
    EXPECT_EQ(*run.checker().figures().strobe_period.min, sc_time(100, SC_NS));
}

TEST(CheckersOnTheDevice, CleanLinesWithTheTimingCheckerRaiseNothing) {
    const DeviceConfig c = DeviceConfig::preset("corrected");
    const test::PinRun run =
        test::run_pin(with_timing(c, tb::TimingLimits::for_zero_delay()),
                      {test::line_job(c, {0, 0, 1}, {1, 0, 0}, 30), test::line_job(c, {0, 1, 0}, {0, 0.6, 0.8}, 20)});
    EXPECT_EQ(run.result.errors, 0);
    EXPECT_EQ(run.bench->timing_checker()->errors().by_kind(), Kinds{});
    EXPECT_EQ(run.bench->protocol_checker().errors().by_kind(), Kinds{});
    EXPECT_EQ(run.checker().errors().by_kind(), Kinds{});
}

// Zero delay: on the edge on which 35 falls, registers 46/49 see their multiplexers switch in the
// same instant (open point 10): a race, noted, not an error. A line along which y stays 0 loads 0
// on pins 18/19 and feeds back 0: slice y's multiplexer outputs do not change (no race there) and
// its outcome is indistinguishable; x and z race and take the pin data.
TEST(CheckersOnTheDevice, Op10RaceIsNotedAndEachSliceClassified) {
    const DeviceConfig c = DeviceConfig::preset("corrected");
    const test::PinRun run = test::run_pin(with_timing(c, tb::TimingLimits::for_zero_delay()),
                                           {test::line_job(c, {0.6, 0, 0.8}, {0, 0, 1}, 8)});
    const tb::TimingChecker& t = *run.bench->timing_checker();
    EXPECT_EQ(run.result.errors, 0);
    EXPECT_EQ(t.errors().by_kind(), Kinds{});
    EXPECT_EQ(t.errors().warnings("op10-race"), 4);
    ASSERT_EQ(t.op10().size(), 6u);
    EXPECT_EQ(outcomes(t, tb::Op10Outcome::indistinguishable), 2);
    EXPECT_EQ(outcomes(t, tb::Op10Outcome::pin_data), 4);
    for (const auto& capture : t.op10()) {
        if (capture.outcome == tb::Op10Outcome::indistinguishable) {
            EXPECT_EQ(capture.register_name.rfind("slice_y.", 0), 0u) << capture.register_name;
        }
    }
}
