// Timing of the pin-level device through the full testbench: zero delay and typical 74LS
// delays, the race of open point 10, the limits of the handshake, an injected set-up violation,
// and a clock too fast for the typical delays.
#include <gtest/gtest.h>

#include <algorithm>

#include <normgen/ref/line_setup.hpp>
#include "sim/testbench.hpp"

namespace normgen::tb {
namespace {

using sc_core::SC_NS;
using sc_core::sc_time;

struct TimedRun {
    TestbenchOptions options;
    std::unique_ptr<Testbench> bench;
    RunResult result;
};

// One line of n = 6 between two non-parallel unit normals, every component distinguishable.
TimedRun run_line(const std::string& variant, const pin::DelayProfile& delays, sc_time period,
                  const TimingLimits& limits, const DriverTiming& timing = {}) {
    TimedRun r;
    r.options.config = DeviceConfig::preset(variant);
    r.options.clock_period = period;
    r.options.delays = delays;
    r.options.timing = timing;
    r.options.timing_checks = limits;
    r.bench = std::make_unique<Testbench>("tb", r.options);
    const auto setup = ref::setup_line({0.6, 0.0, 0.8}, {0.0, 0.6, 0.8}, 6, r.options.config);
    r.bench->add_line({setup, r.options.config.variant.strobes_per_line(6)});
    r.result = r.bench->run();
    return r;
}

long long count_of(const std::vector<Op10Capture>& captures, Op10Outcome outcome) {
    return std::count_if(captures.begin(), captures.end(),
                         [outcome](const Op10Capture& c) { return c.outcome == outcome; });
}

const DriverTiming wide_driver{sc_time(50, SC_NS), sc_time(50, SC_NS), sc_time(50, SC_NS)};

TEST(DeviceTiming, ZeroDelayLineIsCleanAndTheRaceTakesThePinData) {
    const TimedRun r = run_line("corrected", {}, sc_time(100, SC_NS), TimingLimits::for_zero_delay());
    const TimingChecker& t = *r.bench->timing_checker();
    EXPECT_EQ(r.result.errors, 0);
    EXPECT_EQ(t.record().strobe_rises.size(), 4u);
    // Strobes are the high phases of 32 while 35 = 1: period P, width P/2.
    EXPECT_EQ(*t.record().strobe_width.min, sc_time(50, SC_NS));
    EXPECT_EQ(*t.record().strobe_width.max, sc_time(50, SC_NS));
    // OP10: all six registers 46/49 are written on the edge on which 35 falls; in the cycle view
    // the multiplexers switch to the pins in an earlier delta cycle, so the pin data wins.
    ASSERT_EQ(t.op10().size(), 6u);
    EXPECT_EQ(count_of(t.op10(), Op10Outcome::pin_data), 6);
    for (const auto& c : t.op10()) EXPECT_EQ(c.mux_skew_ns().value_or(-1), 0.0) << c.register_name;
    EXPECT_EQ(r.bench->checker().errors().count(), 0);
}

TEST(DeviceTiming, TypicalDelaysAtASlowClockAreCleanAndTheRaceTakesTheFeedback) {
    const pin::DelayProfile d = pin::DelayProfile::typical(DeviceConfig::preset("corrected").arith.width);
    const TimedRun r = run_line("corrected", d, sc_time(600, SC_NS), TimingLimits::for_ttl(), wide_driver);
    const TimingChecker& t = *r.bench->timing_checker();
    EXPECT_EQ(r.result.errors, 0);
    for (const auto& p : t.paths()) EXPECT_GE(p.slack_ns(), 0) << describe(p);
    ASSERT_EQ(t.op10().size(), 6u);
    EXPECT_EQ(count_of(t.op10(), Op10Outcome::feedback), 6);
    // The write edge is 3 gates after the falling clock (AND 42, inverter 43, AND 45/48); the
    // select reaches the mux output through inverter 40, flip-flop 41 and the mux.
    const double expected_ns = (d.gate + d.flip_flop + d.mux - 3 * d.gate).to_seconds() * 1e9;
    for (const auto& c : t.op10()) EXPECT_DOUBLE_EQ(c.mux_skew_ns().value_or(-1), expected_ns) << c.register_name;
    // Start -> 35 and last strobe -> 35 carry the flip-flop's delay: real skew against 32.
    const auto& f = r.bench->checker().figures();
    EXPECT_EQ(f.strobe_period.samples, 3);
    EXPECT_EQ(*f.strobe_period.min, r.options.clock_period);
    EXPECT_EQ(*f.last_strobe_to_idle.min, r.options.clock_period / 2 + d.flip_flop);
}

TEST(DeviceTiming, LiteralMultiplexerTakesTheOppositeSideOfTheRace) {
    // The patent's mux polarity (OP5) on a working control unit (OP3 inactive, OP6 rising).
    TimedRun r;
    r.options.config = DeviceConfig::preset("patent");
    r.options.config.variant.flip_flop_set = FlipFlopSet::inactive;
    r.options.timing_checks = TimingLimits::for_zero_delay();
    r.bench = std::make_unique<Testbench>("tb", r.options);
    const auto setup = ref::setup_line({0.6, 0.0, 0.8}, {0.0, 0.6, 0.8}, 6, r.options.config);
    r.bench->add_line({setup, r.options.config.variant.strobes_per_line(6)});
    r.result = r.bench->run();
    ASSERT_EQ(r.bench->timing_checker()->op10().size(), 6u);
    EXPECT_EQ(count_of(r.bench->timing_checker()->op10(), Op10Outcome::feedback), 6);
}

TEST(DeviceTiming, TypicalDelaysAtA100nsClockAreFlaggedByThePathChecks) {
    const pin::DelayProfile d = pin::DelayProfile::typical(DeviceConfig::preset("corrected").arith.width);
    const TimedRun r = run_line("corrected", d, sc_time(100, SC_NS), TimingLimits::for_ttl(), wide_driver);
    const TimingChecker& t = *r.bench->timing_checker();
    // The multiplier-adder path outlasts the half period before the strobe on 34: the strobed
    // normals are stale (the scoreboard sees it) and the path check says why.
    EXPECT_GT(r.bench->scoreboard().summary().mismatches, 0);
    EXPECT_GE(t.errors().count("path"), 1);
    const auto strobe_path = std::find_if(t.paths().begin(), t.paths().end(), [](const TimingPath& p) {
        return p.name.find("strobe on 34") != std::string::npos;
    });
    ASSERT_NE(strobe_path, t.paths().end());
    EXPECT_LT(strobe_path->slack_ns(), 0);
    EXPECT_GT(strobe_path->min_period_ns, 100);
}

TEST(DeviceTiming, InjectedSetupViolationAtRegister46IsCaught) {
    // The driver changes pin 16 and starts the 8 ns low pulse on 27 at once: the data reaches
    // register 46 through mux 44 (15 ns) only 3 ns before the write edge from AND 45.
    const DriverTiming tight{sc_time(0, SC_NS), sc_time(8, SC_NS), sc_time(50, SC_NS)};
    const pin::DelayProfile d = pin::DelayProfile::typical(DeviceConfig::preset("corrected").arith.width);
    const TimedRun r = run_line("corrected", d, sc_time(600, SC_NS), TimingLimits::for_ttl(), tight);
    const auto& findings = r.bench->timing_checker()->findings();
    const auto at_46 = std::find_if(findings.begin(), findings.end(), [](const TimingViolation& v) {
        return v.where == "slice_x.register_3.register_46" && v.kind == "setup";
    });
    ASSERT_NE(at_46, findings.end());
    EXPECT_EQ(at_46->edge_time - at_46->change_time, tight.pulse + d.gate - d.mux);
    EXPECT_EQ(r.bench->timing_checker()->errors().count("setup"),
              2);  // registers 3 and 11: N(0).y = 0 leaves pin 18 still
    EXPECT_GT(r.result.errors, 0);
}

}  // namespace
}  // namespace normgen::tb
