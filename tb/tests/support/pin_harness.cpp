#include "tests/support/pin_harness.hpp"

#include <cmath>

namespace normgen::test {

PinRun run_pin(const tb::TestbenchOptions& options, const std::vector<tb::LineJob>& jobs) {
    PinRun run;
    run.bench = std::make_unique<tb::Testbench>("tb", options);
    for (const auto& job : jobs) run.bench->add_line(job);
    run.result = run.bench->run();
    return run;
}

PinRun run_pin(const DeviceConfig& config, const std::vector<tb::LineJob>& jobs) {
    tb::TestbenchOptions options;
    options.config = config;
    return run_pin(options, jobs);
}

tb::LineJob line_job(const DeviceConfig& config, ref::Vec3 na, ref::Vec3 nb, long long pixels) {
    return {ref::setup_line(na, nb, pixels, config), config.variant.strobes_per_line(pixels)};
}

ref::Vec3 random_unit(std::mt19937_64& rng) {
    std::normal_distribution<double> g;
    ref::Vec3 v{g(rng), g(rng), g(rng)};
    return (1.0 / ref::norm(v)) * v;
}

std::vector<tb::LineJob> random_lines(const DeviceConfig& config, unsigned seed, int count, long long min_pixels,
                                      long long max_pixels) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<tb::LineJob> jobs;
    for (int k = 0; k < count; ++k) {
        const ref::Vec3 na = random_unit(rng);
        ref::Vec3 nb = random_unit(rng);
        if (k % 4 == 3) nb = na + 0.01 * unit(rng) * random_unit(rng);
        const double log_n =
            std::log(double(min_pixels)) + unit(rng) * std::log(double(max_pixels) / double(min_pixels));
        const long long n = std::min(max_pixels, std::max(min_pixels, std::llround(std::exp(log_n))));
        jobs.push_back(line_job(config, na, nb, n));
    }
    return jobs;
}

DeviceConfig config_with(const std::string& preset, int width, int cos_width, ref::Rounding rounding) {
    DeviceConfig c = DeviceConfig::preset(preset);
    c.arith.width = width;
    c.arith.cos_width = cos_width;
    c.arith.rounding = rounding;
    return c;
}

}  // namespace normgen::test
