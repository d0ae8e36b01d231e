// Open points 1-10 (docs/open-points.md): for each, the patent-literal behaviour and the corrected one, measured
// on the pin-level model (docs/open-points.md).
#include <gtest/gtest.h>

#include "tests/support/pin_harness.hpp"
#include <normgen/pin/process.hpp>

using namespace normgen;
using sc_core::sc_time;

namespace {
DeviceConfig corrected() { return DeviceConfig::preset("corrected"); }

// Records when a wire inside the device rises and falls.
class EdgeProbe : public sc_core::sc_module {
public:
    pin::WireIn in;
    std::vector<sc_time> rises, falls;
    EdgeProbe(sc_core::sc_module_name name, const pin::Wire& wire) : sc_module(name), in("in") {
        in(wire);
        pin::spawn_method(*this, &EdgeProbe::record, "record", {in}, pin::FirstRun::on_trigger);
    }
    void record() { (in.read() ? rises : falls).push_back(sc_core::sc_time_stamp()); }
};

const ref::Vec3 na{0.2, -0.3, 0.93}, nb{0.9, 0.4, -0.17};
}  // namespace

TEST(OpenPoint1, CarryInZeroSubtractsOneLsbMorePerStep) {
    DeviceConfig literal = corrected();
    literal.arith.carry_in = 0;
    const test::PinRun run = test::run_pin(literal, {test::line_job(literal, na, nb, 200)});
    ASSERT_EQ(run.result.errors, 0);  // pins match the carry-in-0 reference bit for bit
    const auto& rows = run.scoreboard().records().at(0).rows;
    const auto exact = ref::reference_line(rows.size() ? run.scoreboard().records()[0].setup : ref::LineSetup{},
                                           corrected().arith, 198);
    long long below = 0;
    for (std::size_t k = 0; k < exact.size(); ++k)
        for (int i = 0; i < 3; ++i) below += rows[k + 2].code[i] < exact[k].code[i];
    EXPECT_GT(below, 3 * 198 * 9 / 10);  // the literal adder is low on (nearly) every component
    EXPECT_EQ(rows[2].code[0], exact[0].code[0] - 1);  // first step: exactly one LSB
}

TEST(OpenPoint1, CarryInOneKeepsAParallelLineExact) {
    const DeviceConfig c = corrected();
    const test::PinRun run = test::run_pin(c, {test::line_job(c, na, na, 300)});
    ASSERT_EQ(run.result.errors, 0);
    for (const auto& row : run.scoreboard().records().at(0).rows)
        EXPECT_EQ(row.code, run.scoreboard().records()[0].setup.n0);
}

TEST(OpenPoint3, GroundedSetInputsHoldTheDeviceBusy) {
    DeviceConfig literal = corrected();
    literal.variant.flip_flop_set = FlipFlopSet::grounded;
    const test::PinRun run = test::run_pin(literal, {test::line_job(literal, na, nb, 10)});
    const auto& e = run.checker().errors();
    EXPECT_GE(e.count("busy-without-start"), 1);  // 35 = 1 from power-up
    EXPECT_GE(e.count("busy-through-reset"), 1);  // a reset pulse on 33 cannot clear it
    EXPECT_GE(e.count("strobe-without-start"), 1);  // 34 strobes every clock
    EXPECT_GE(run.bench->driver().errors().count("stuck-busy"), 1);  // 35 never falls
}

TEST(OpenPoint3, InactiveSetInputsLetTheDeviceWork) {
    const DeviceConfig c = corrected();
    const test::PinRun run = test::run_pin(c, {test::line_job(c, na, nb, 10)});
    EXPECT_EQ(run.result.errors, 0);
}

TEST(OpenPoint4, InvertedQOf39StartsTheDeviceWithoutStart) {
    DeviceConfig literal = corrected();
    literal.variant.ff41_data = Ff41Data::inverted_q_of_39;
    const test::PinRun run = test::run_pin(literal, {test::line_job(literal, na, nb, 10)});
    EXPECT_GE(run.checker().errors().count("busy-without-start"), 1);
    EXPECT_GT(run.result.errors, 0);
}

TEST(OpenPoint4, QOf39AsWiredRunsTheLine) {
    const DeviceConfig c = corrected();
    ASSERT_EQ(c.variant.ff41_data, Ff41Data::q_of_39);
    EXPECT_EQ(test::run_pin(c, {test::line_job(c, na, nb, 10)}).result.errors, 0);
}

TEST(OpenPoint5, TextMuxPolarityLoadsTheFeedbackInsteadOfThePins) {
    DeviceConfig literal = corrected();
    literal.variant.mux_select = MuxSelect::text;
    const test::PinRun run = test::run_pin(literal, {test::line_job(literal, na, nb, 10)});
    EXPECT_EQ(run.scoreboard().summary().mismatches, 8);
    const auto& record = run.scoreboard().records().at(0);
    const auto n2 = ref::reference_line(record.setup, literal.arith, 1).at(0).code;
    // The idle load stored the feedback (power-up zeros), so the first strobe shows 0; while busy
    // the multiplexers pass the pins, so every edge of 36 reloads N(0), N(1): N(2) forever.
    EXPECT_EQ(record.rows[2].code, (std::array<ref::code_t, 3>{0, 0, 0}));
    for (std::size_t t = 3; t < record.rows.size(); ++t) EXPECT_EQ(record.rows[t].code, n2) << "t=" << t;
}

TEST(OpenPoint5, WorkingMuxPolarityLoadsThePins) {
    const DeviceConfig c = corrected();
    EXPECT_EQ(test::run_pin(c, {test::line_job(c, na, nb, 10)}).result.errors, 0);
}

namespace {
// Start pulse edges on 31 and the moment flip-flop 39 sets.
struct StartEdges {
    sc_time start_fall, start_rise, ff39_set;
};
StartEdges measure_start(StartEdge edge) {
    DeviceConfig c = corrected();
    c.variant.start_edge = edge;
    tb::TestbenchOptions o;
    o.config = c;
    auto bench = std::make_unique<tb::Testbench>("tb", o);
    EdgeProbe start("start_probe", *dynamic_cast<const pin::Wire*>(bench->device().pin_31_start_n.get_interface()));
    EdgeProbe ff39("ff39_probe", bench->device().control_unit_15().flip_flop_39_q());
    bench->add_line(test::line_job(c, na, nb, 10));
    const tb::RunResult r = bench->run();
    EXPECT_EQ(r.errors, 0);
    return {start.falls.at(0), start.rises.at(0), ff39.rises.at(0)};
}
}  // namespace

TEST(OpenPoint6, LeadingEdgeReadingSetsFlipFlop39WhenStartFalls) {
    const StartEdges e = measure_start(StartEdge::leading_falling);
    EXPECT_EQ(e.ff39_set, e.start_fall);
}

TEST(OpenPoint6, A7474SetsFlipFlop39WhenStartRises) {
    const StartEdges e = measure_start(StartEdge::rising);
    EXPECT_EQ(e.ff39_set, e.start_rise);
    EXPECT_LT(e.start_fall, e.start_rise);
}

TEST(OpenPoint7, Pin34IsLowHalfOfEveryBusyCycleSoOnly35MeansReady) {
    const DeviceConfig c = corrected();
    const test::PinRun run = test::run_pin(c, {test::line_job(c, na, nb, 30)});
    ASSERT_EQ(run.result.errors, 0);
    const auto& f = run.checker().figures();
    // 34 = 0 between strobes while 35 stays 1: "0 on 34 = ready" would load mid-line
    EXPECT_LT(*f.strobe_width.max, *f.strobe_period.min);
    EXPECT_EQ(f.strobes_per_line.at(0), 28);
}

TEST(OpenPoint8, ClaimWiringLeavesRegister7UnloadedAndBreaksOnlyY) {
    DeviceConfig literal = corrected();
    literal.variant.pin27_wiring = Pin27Wiring::claim;
    const test::PinRun run = test::run_pin(literal, {test::line_job(literal, na, nb, 12)});
    const auto& record = run.scoreboard().records().at(0);
    const auto expected = ref::reference_line(record.setup, literal.arith, 10);
    int wrong[3] = {0, 0, 0};
    for (std::size_t k = 0; k < expected.size(); ++k)
        for (int i = 0; i < 3; ++i) wrong[i] += record.rows[k + 2].code[i] != expected[k].code[i];
    EXPECT_EQ(wrong[0], 0);
    EXPECT_EQ(wrong[1], 10);
    EXPECT_EQ(wrong[2], 0);
}

TEST(OpenPoint8, DescriptionWiringLoadsEveryRegister) {
    const DeviceConfig c = corrected();
    EXPECT_EQ(test::run_pin(c, {test::line_job(c, na, nb, 12)}).result.errors, 0);
}

TEST(OpenPoint9, CounterLoadedWithNMinus2StrobesNMinus1Normals) {
    DeviceConfig literal = corrected();
    literal.variant.counter_load = CounterLoad::n_minus_2;
    std::vector<tb::LineJob> jobs;
    for (long long n = 3; n <= 12; ++n) {
        tb::LineJob job = test::line_job(literal, na, nb, n);
        job.expected_strobes = n - 1;  // measured, not derived: the checker fails if it is not so
        jobs.push_back(job);
    }
    const test::PinRun run = test::run_pin(literal, jobs);
    EXPECT_EQ(run.result.errors, 0);
    const auto& records = run.scoreboard().records();
    for (const auto& rec : records) EXPECT_FALSE(rec.rows.back().in_line);  // the extra one is N(n)
}

TEST(OpenPoint9, CounterLoadedWithNMinus3StrobesExactlyNMinus2Normals) {
    const DeviceConfig c = corrected();
    std::vector<tb::LineJob> jobs;
    for (long long n = 3; n <= 12; ++n) {
        tb::LineJob job = test::line_job(c, na, nb, n);
        job.expected_strobes = n - 2;
        jobs.push_back(job);
    }
    const test::PinRun run = test::run_pin(c, jobs);
    EXPECT_EQ(run.result.errors, 0);
    for (const auto& rec : run.scoreboard().records()) {
        EXPECT_EQ(rec.rows.back().t, rec.setup.pixels - 1);
        EXPECT_TRUE(rec.rows.back().in_line);
    }
}

TEST(OpenPoint10, ZeroDelayRaceLetsTheMultiplexerWinOnTheLastEdge) {
    // 35 falls and 36 rises on the same clock edge; with zero delays the select change reaches
    // the multiplexers a delta before the write strobe reaches registers 46/49, so the last write
    // stores pins 16/17, not the feedback. The next line is loaded afresh, so no normal changes.
    const DeviceConfig c = corrected();
    const tb::LineJob first = test::line_job(c, na, nb, 9), second = test::line_job(c, nb, na, 7);
    const test::PinRun run = test::run_pin(c, {first, second});
    EXPECT_EQ(run.result.errors, 0);
    const auto& x = run.bench->device().slice(0);
    EXPECT_EQ(x.register_prev().storage().stored(), second.setup.n0[0]);
    EXPECT_EQ(x.register_cur().storage().stored(), second.setup.n1[0]);
}
