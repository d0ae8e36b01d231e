// The pin-level facts the TLM timing model is built on, measured on the existing pin testbench
// (tb::Testbench with tb::LineDriver), not on the transactor: a strobe on 34 every clock period,
// high for half of it, 35 falling half a period after the last strobe, counter value + 1 strobes,
// and 35 rising on the first falling clock edge after Start's rising edge.
#include <gtest/gtest.h>

#include <normgen/tlm/line_timing.hpp>
#include "tests/support/pin_harness.hpp"

using namespace normgen;
using sc_core::sc_time;

namespace {
void expect_timing_model_figures(sc_time period) {
    tb::TestbenchOptions options;
    options.config = DeviceConfig::preset("corrected");
    options.clock_period = period;
    const auto jobs = test::random_lines(options.config, 21, 40, 3, 300);
    const test::PinRun run = test::run_pin(options, jobs);
    ASSERT_TRUE(run.result.finished);
    ASSERT_EQ(run.result.errors, 0);
    const tlm_model::ClockTimeline clock(period);
    const auto& f = run.checker().figures();
    EXPECT_EQ(*f.strobe_period.min, clock.cycle());
    EXPECT_EQ(*f.strobe_period.max, clock.cycle());
    EXPECT_EQ(*f.strobe_width.min, clock.half());
    EXPECT_EQ(*f.strobe_width.max, clock.half());
    EXPECT_EQ(*f.last_strobe_to_idle.min, clock.half());
    EXPECT_EQ(*f.last_strobe_to_idle.max, clock.half());
    // Start's falling edge -> 35: the pulse (rising edge sets 39), then up to one cycle to a falling edge.
    const tlm_model::SequenceTiming timing;
    EXPECT_GT(*f.start_to_busy.min, timing.pulse);
    EXPECT_LE(*f.start_to_busy.max, timing.pulse + clock.cycle());
    ASSERT_EQ(f.strobes_per_line.size(), jobs.size());
    for (std::size_t i = 0; i < jobs.size(); ++i)
        EXPECT_EQ(f.strobes_per_line[i],
                  tlm_model::strobes_for_count(jobs[i].setup.counter, options.config.counter_width));
}
}  // namespace

namespace {
// A clock period of 32 in ps and the name of the case.
struct Period {
    const char* name;
    long long ps;
};

class PinTiming : public ::testing::TestWithParam<Period> {};
void PrintTo(const Period& p, std::ostream* os) { *os << p.ps << " ps"; }  // not the bytes, in ctest -N
}  // namespace

TEST_P(PinTiming, FiguresOfTheTimingModel) {
    expect_timing_model_figures(sc_time(static_cast<double>(GetParam().ps), sc_core::SC_PS));
}

INSTANTIATE_TEST_SUITE_P(Clocks, PinTiming,
                         ::testing::Values(Period{"At100ns", 100000}, Period{"AtAnOddPicosecondPeriod", 37501}),
                         [](const ::testing::TestParamInfo<Period>& info) { return std::string(info.param.name); });
