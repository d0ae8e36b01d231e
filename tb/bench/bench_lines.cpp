#include "bench/bench_lines.hpp"

#include <random>

namespace normgen::bench {

namespace {
ref::Vec3 random_unit(std::mt19937_64& rng) {
    std::normal_distribution<double> normal;
    ref::Vec3 v{normal(rng), normal(rng), normal(rng)};
    return (1.0 / ref::norm(v)) * v;
}
}  // namespace

std::vector<ref::LineSetup> seeded_lines(const DeviceConfig& config, long long lines, long long pixels,
                                         unsigned long long seed) {
    std::mt19937_64 rng(seed);
    std::vector<ref::LineSetup> setups;
    setups.reserve(static_cast<std::size_t>(lines));
    while (static_cast<long long>(setups.size()) < lines) {
        const ref::Vec3 na = random_unit(rng);
        ref::Vec3 nb = random_unit(rng);
        if (setups.size() % 4 == 3) nb = na + 0.01 * random_unit(rng);
        if (ref::dot(na, nb) < -0.999) continue;  // nearly antiparallel: setup_line rejects it
        setups.push_back(ref::setup_line(na, nb, pixels, config));
    }
    return setups;
}

long long expected_normals(const DeviceConfig& config, const std::vector<ref::LineSetup>& lines) {
    long long n = 0;
    for (const auto& l : lines) n += config.variant.strobes_per_line(l.pixels);
    return n;
}

}  // namespace normgen::bench
