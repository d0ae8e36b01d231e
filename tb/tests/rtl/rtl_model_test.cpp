// `--model rtl` (docs/rtl.md): the Verilated device against the pin-level one on the same nets,
// code for code and edge for edge of 34/35, and through the testbench's scoreboard and checkers.
// The cache entries these use are built by the rtl_model_cache_* fixtures.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <tuple>

#include "tests/rtl/lock_step.hpp"
#include "tests/support/pin_harness.hpp"

namespace normgen::test {
namespace {

using Config = std::tuple<int, ref::Rounding>;

DeviceConfig corrected(const Config& c) {
    return config_with("corrected", std::get<0>(c), std::get<0>(c), std::get<1>(c));
}

std::string config_name(const testing::TestParamInfo<Config>& info) {
    return "W" + std::to_string(std::get<0>(info.param)) +
           (std::get<1>(info.param) == ref::Rounding::nearest ? "Nearest" : "Truncate");
}

void expect_lock_step(const DeviceConfig& config, int lines, unsigned seed) {
    const auto jobs = random_lines(config, seed, lines, 3, 64);
    LockStep run(config, config, jobs);
    EXPECT_TRUE(run.result.finished);
    EXPECT_EQ(run.result.errors, 0);
    long long strobes = 0;
    for (const auto& job : jobs) strobes += job.expected_strobes;
    // Every strobe is a rise and a fall of 34, every line a rise and a fall of 35.
    EXPECT_EQ(run.pin_trace.events.size(), static_cast<std::size_t>(2 * strobes + 2 * lines));
    EXPECT_EQ(first_difference(run.pin_trace.events, run.rtl_trace.events), "");
}

class RtlLockStep : public testing::TestWithParam<Config> {};

TEST_P(RtlLockStep, TwentyLinesEqualThePinModelInEveryCodeAndEdge) { expect_lock_step(corrected(GetParam()), 20, 15); }

class RegressionRtlLockStep : public testing::TestWithParam<Config> {};

TEST_P(RegressionRtlLockStep, TenThousandLinesEqualThePinModel) {
    expect_lock_step(corrected(GetParam()), 10000, 1015);
}

const auto configs = testing::Values(Config{16, ref::Rounding::truncate}, Config{16, ref::Rounding::nearest},
                                     Config{24, ref::Rounding::truncate}, Config{24, ref::Rounding::nearest});
INSTANTIATE_TEST_SUITE_P(Widths, RtlLockStep, configs, config_name);
INSTANTIATE_TEST_SUITE_P(Widths, RegressionRtlLockStep, configs, config_name);

// The comparison can fail: the Verilog of truncating products against the pin model rounding.
TEST(RtlLockStepNegative, AnotherRoundingDiffersFromThePinModel) {
    const DeviceConfig pin_config = corrected({16, ref::Rounding::nearest});
    const auto jobs = random_lines(pin_config, 15, 20, 3, 64);
    LockStep run(pin_config, corrected({16, ref::Rounding::truncate}), jobs);
    EXPECT_EQ(run.result.errors, 0);  // the pin side is right
    const std::string difference = first_difference(run.pin_trace.events, run.rtl_trace.events);
    EXPECT_NE(difference, "");
    EXPECT_NE(difference.find("34 rises"), std::string::npos) << difference;  // a code, not an edge
}

// The rtl device in the testbench's slot: the scoreboard, handshake, protocol and timing checkers
// pass as for the pin model, and the VCD has the 20 pins (and the decimal copies of the fixed-point ones).
TEST(RtlTestbench, ScoreboardAndCheckersPassWithAVcdOfThePins) {
    const DeviceConfig config = DeviceConfig::preset("corrected");
    tb::TestbenchOptions options;
    options.config = config;
    options.model = tb::Model::rtl;
    options.timing_checks = tb::TimingLimits{};
    options.vcd_path = "rtl_testbench";  // in the test's working directory, its build tree; removed below
    const auto jobs = random_lines(config, 16, 20, 3, 64);
    PinRun run = run_pin(options, jobs);
    EXPECT_TRUE(run.result.finished);
    EXPECT_EQ(run.result.errors, 0);
    long long strobes = 0;
    for (const auto& job : jobs) strobes += job.expected_strobes;
    EXPECT_EQ(run.scoreboard().summary().normals, strobes);
    EXPECT_EQ(run.scoreboard().summary().mismatches, 0);
    EXPECT_EQ(run.checker().figures().strobes_per_line.size(), jobs.size());
    EXPECT_EQ(run.scoreboard().records().front().model, "rtl");
    EXPECT_FALSE(run.bench->timing_checker()->watches_registers());
    EXPECT_THROW(run.bench->device(), std::logic_error);
    ASSERT_NE(run.bench->rtl_device(), nullptr);
    EXPECT_TRUE(std::filesystem::exists(run.bench->rtl_device()->library()));

    run.bench.reset();  // closes the VCD
    std::ifstream vcd(options.vcd_path + ".vcd");
    const std::string text((std::istreambuf_iterator<char>(vcd)), std::istreambuf_iterator<char>());
    const auto count = [&text](const std::string& what) {
        std::size_t n = 0;
        for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
        return n;
    };
    EXPECT_EQ(count("$var wire"), 20u);
    EXPECT_EQ(count("$var real"), 10u);  // the decimal copies of pins 16-22 and 24-26
    EXPECT_NE(text.find("pin_35_busy"), std::string::npos);
    std::filesystem::remove(options.vcd_path + ".vcd");
}

}  // namespace
}  // namespace normgen::test
