// Protocol misuse on the input pins, committed on purpose by the driver: the protocol and
// handshake checkers must report each case, the device then does what the hardware would
// (docs/misuse.md), and a clean line afterwards comes out bit-exact.
#include <gtest/gtest.h>

#include "tests/support/pin_harness.hpp"
#include <normgen/ref/reference_line.hpp>

using namespace normgen;

namespace {

DeviceConfig corrected() { return DeviceConfig::preset("corrected"); }

constexpr long long misused_pixels = 30;  // 28 strobes in the corrected variant

tb::LineJob misused(const DeviceConfig& c, tb::Misuse misuse, long long after_strobes = 5) {
    tb::LineJob job = test::line_job(c, {0, 0, 1}, {1, 0, 0}, misused_pixels);
    job.misuse = misuse;
    job.after_strobes = after_strobes;
    return job;
}

tb::LineJob clean(const DeviceConfig& c) { return test::line_job(c, {0, 1, 0}, {0, 0.6, 0.8}, 20); }

// Pixels of line `index` whose codes differ from the reference of `job`.
long long wrong_pixels(const test::PinRun& run, std::size_t index, const tb::LineJob& job, const DeviceConfig& c) {
    const auto& rows = run.scoreboard().records().at(index).rows;
    const auto expected = ref::reference_line(job.setup, c.arith, job.expected_strobes);
    long long wrong = 0, compared = 0;
    for (const auto& row : rows) {
        if (row.t < 2 || row.t - 2 >= static_cast<long long>(expected.size())) continue;
        ++compared;
        wrong += row.code != expected[row.t - 2].code ? 1 : 0;
    }
    return compared == job.expected_strobes ? wrong : -1;  // -1: strobes missing
}

const tb::ErrorLog& protocol(const test::PinRun& run) { return run.bench->protocol_checker().errors(); }

}  // namespace

TEST(Misuse, StartWhileBusyIsReportedAndIgnoredByTheDevice) {
    const DeviceConfig c = corrected();
    const tb::LineJob job = misused(c, tb::Misuse::start_while_busy);
    const test::PinRun run = test::run_pin(c, {job, clean(c)});
    EXPECT_EQ(run.checker().errors().count("start-while-busy"), 1);
    EXPECT_EQ(run.result.errors, 1);
    // Flip-flop 39 is already set: the line runs to its end undisturbed.
    EXPECT_EQ(run.checker().figures().strobes_per_line, (std::vector<long long>{28, 18}));
    EXPECT_EQ(wrong_pixels(run, 0, job, c), 0);
    EXPECT_EQ(wrong_pixels(run, 1, clean(c), c), 0);
}

TEST(Misuse, LoadWhileBusyIsReportedAndCorruptsTheRestOfTheLine) {
    const DeviceConfig c = corrected();
    const tb::LineJob job = misused(c, tb::Misuse::load_while_busy);
    const test::PinRun run = test::run_pin(c, {job, clean(c)});
    EXPECT_EQ(protocol(run).count("load-while-busy"), 2);  // 27 and 28
    // The extra write edges step registers 3/7/11 and 4/8/12 through their feedback inputs
    // out of turn: every normal after them is wrong, the count of strobes is not changed.
    EXPECT_EQ(run.checker().figures().strobes_per_line, (std::vector<long long>{28, 18}));
    const long long wrong = wrong_pixels(run, 0, job, c);
    EXPECT_GE(wrong, 28 - 5 - 1);
    EXPECT_EQ(run.scoreboard().errors().count("mismatch"), wrong);
    EXPECT_EQ(wrong_pixels(run, 1, clean(c), c), 0);
}

TEST(Misuse, StartWithoutLoadReplaysThePinsForAWrappedCount) {
    DeviceConfig c = corrected();
    c.counter_width = 6;
    const tb::LineJob first = test::line_job(c, {0, 0, 1}, {1, 0, 0}, misused_pixels);
    // Counter 14 stopped at 0; without a load on 30 it wraps to 2^6 - 1 and gives 2^6 strobes.
    // Zero delay: open point 10's race stored pins 16-21 when the last line ended, and they still
    // hold the last line's data, so the device replays that line past its end.
    tb::LineJob again = first;
    again.misuse = tb::Misuse::start_without_load;
    again.expected_strobes = 64;
    const test::PinRun run = test::run_pin(c, {first, again, clean(c)});
    EXPECT_EQ(protocol(run).count("start-without-load"), 1);
    EXPECT_EQ(run.result.errors, 1);
    EXPECT_EQ(run.checker().figures().strobes_per_line, (std::vector<long long>{28, 64, 18}));
    EXPECT_EQ(wrong_pixels(run, 1, again, c), 0);
    EXPECT_EQ(wrong_pixels(run, 2, clean(c), c), 0);
}

TEST(Misuse, ClockStoppedMidLineIsReportedAndTheLineResumes) {
    const DeviceConfig c = corrected();
    tb::LineJob job = misused(c, tb::Misuse::clock_stopped);
    job.stop_cycles = 6;
    const test::PinRun run = test::run_pin(c, {job, clean(c)});
    EXPECT_EQ(protocol(run).count("clock-stopped"), 1);
    EXPECT_EQ(run.result.errors, 1);
    // Every state element is static: the line pauses and resumes where it stood.
    EXPECT_EQ(run.checker().figures().strobes_per_line, (std::vector<long long>{28, 18}));
    EXPECT_EQ(wrong_pixels(run, 0, job, c), 0);
    EXPECT_EQ(wrong_pixels(run, 1, clean(c), c), 0);
    // The strobe period shows the gap.
    EXPECT_GE(*run.checker().figures().strobe_period.max, 6.0 * sc_core::sc_time(100, sc_core::SC_NS));
}

TEST(Misuse, LoadHeldLowKeepsTheDeviceBusyUntilReleasedAndReset) {
    const DeviceConfig c = corrected();
    const tb::LineJob job = misused(c, tb::Misuse::load_held_low);
    const test::PinRun run = test::run_pin(c, {job, clean(c)});
    EXPECT_EQ(protocol(run).count("load-held-low"), 1);
    EXPECT_EQ(protocol(run).count("load-while-busy"), 1);  // 30 fell mid-line
    // Counter 14 reloads on every clock while 30 is low: the borrow never comes, 35 stays 1 and
    // 34 keeps strobing the recurrence until the driver gives up, releases 30 and resets.
    EXPECT_EQ(run.bench->driver().errors().count("stuck-busy"), 1);
    EXPECT_EQ(protocol(run).warnings("reset-while-busy"), 1);
    const auto& strobes = run.checker().figures().strobes_per_line;
    ASSERT_EQ(strobes.size(), 2u);
    EXPECT_GT(strobes[0], 28);
    EXPECT_EQ(strobes[1], 18);
    EXPECT_EQ(wrong_pixels(run, 0, job, c), 0);  // the line's own 28 normals are right
    EXPECT_EQ(wrong_pixels(run, 1, clean(c), c), 0);
    EXPECT_TRUE(run.result.finished);
}

TEST(Misuse, OverlappingWritesAreAWarningAndStillLoadTheLine) {
    const DeviceConfig c = corrected();
    const tb::LineJob job = misused(c, tb::Misuse::overlapping_writes);
    const test::PinRun run = test::run_pin(c, {job, clean(c)});
    EXPECT_EQ(protocol(run).warnings("overlapping-writes"), 2);  // 28 and 29 fell while 27 was low
    EXPECT_EQ(run.result.errors, 0);
    // Each register writes on its own strobe's rising edge, with the same data on the pins.
    EXPECT_EQ(wrong_pixels(run, 0, job, c), 0);
    EXPECT_EQ(wrong_pixels(run, 1, clean(c), c), 0);
}

TEST(Misuse, ResetMidLineIsAWarningAndTheNextLineIsClean) {
    const DeviceConfig c = corrected();
    const tb::LineJob job = misused(c, tb::Misuse::reset_mid_line);
    const test::PinRun run = test::run_pin(c, {job, clean(c)});
    EXPECT_EQ(protocol(run).warnings("reset-while-busy"), 1);
    EXPECT_EQ(run.result.errors, 0);
    EXPECT_EQ(run.checker().figures().strobes_per_line, (std::vector<long long>{5, 18}));
    EXPECT_EQ(wrong_pixels(run, 1, clean(c), c), 0);
}

TEST(Misuse, CleanLinesRaiseNoProtocolFinding) {
    const DeviceConfig c = corrected();
    const test::PinRun run = test::run_pin(c, {clean(c), misused(c, tb::Misuse::none), clean(c)});
    EXPECT_EQ(run.result.errors, 0);
    EXPECT_EQ(protocol(run).count(), 0);
    EXPECT_TRUE(protocol(run).by_kind().empty());
    EXPECT_EQ(protocol(run).warnings("overlapping-writes") + protocol(run).warnings("reset-while-busy"), 0);
}

TEST(Misuse, StartWithoutLoadWithDelaysContinuesFromTheLastPair) {
    tb::TestbenchOptions o;
    o.config = corrected();
    o.config.counter_width = 6;
    o.delays = pin::DelayProfile::typical(o.config.arith.width);
    o.clock_period = sc_core::sc_time(1000, sc_core::SC_NS);
    const tb::LineJob first = test::line_job(o.config, {0, 0, 1}, {1, 0, 0}, misused_pixels);
    // With delays the feedback wins open point 10's race: the registers keep N(n-2), N(n-1)
    // and the wrapped count continues the recurrence past N_B, i.e. the same line extended.
    tb::LineJob again = first;
    again.misuse = tb::Misuse::start_without_load;
    again.expected_strobes = 64;
    const test::PinRun run = test::run_pin(o, {first, again});
    EXPECT_EQ(protocol(run).count("start-without-load"), 1);
    ASSERT_EQ(run.checker().figures().strobes_per_line, (std::vector<long long>{28, 64}));
    const auto& rows = run.scoreboard().records().at(1).rows;
    const auto extended = ref::reference_line(first.setup, o.config.arith, 28 + 64);
    long long continued = 0;
    for (const auto& row : rows)
        if (row.t >= 2 && row.t < 66) continued += row.code == extended.at(row.t - 2 + 28).code ? 1 : 0;
    EXPECT_EQ(continued, 64);
}
