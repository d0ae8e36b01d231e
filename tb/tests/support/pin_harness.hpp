#pragma once
// Builds the pin-level testbench for one configuration, runs a list of lines through it, and
// makes seeded random lines. One run per test process.
#include <memory>
#include <random>
#include <vector>

#include "sim/testbench.hpp"

namespace normgen::test {

struct PinRun {
    std::unique_ptr<tb::Testbench> bench;
    tb::RunResult result;
    const tb::Scoreboard& scoreboard() const { return bench->scoreboard(); }
    const tb::HandshakeChecker& checker() const { return bench->checker(); }
};

PinRun run_pin(const tb::TestbenchOptions& options, const std::vector<tb::LineJob>& jobs);
PinRun run_pin(const DeviceConfig& config, const std::vector<tb::LineJob>& jobs);

tb::LineJob line_job(const DeviceConfig& config, ref::Vec3 na, ref::Vec3 nb, long long pixels);

ref::Vec3 random_unit(std::mt19937_64& rng);
// Random unit pairs, a quarter of them near-parallel (angle below ~0.5 degree), pixel counts
// log-uniform in [min_pixels, max_pixels].
std::vector<tb::LineJob> random_lines(const DeviceConfig& config, unsigned seed, int count, long long min_pixels,
                                      long long max_pixels);

DeviceConfig config_with(const std::string& preset, int width, int cos_width, ref::Rounding rounding);

}  // namespace normgen::test
