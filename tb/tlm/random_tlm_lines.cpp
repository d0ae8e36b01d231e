#include "tlm/random_tlm_lines.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace normgen::tb {

using sc_core::sc_time;

namespace {
ref::Vec3 random_unit(std::mt19937_64& rng) {
    std::normal_distribution<double> g;
    const ref::Vec3 v{g(rng), g(rng), g(rng)};
    return (1.0 / ref::norm(v)) * v;
}

sc_time picoseconds(std::mt19937_64& rng, sc_time below) {
    return sc_time::from_value(std::uniform_int_distribution<sc_time::value_type>(0, below.value() - 1)(rng));
}
}  // namespace

std::vector<TlmLine> random_tlm_lines(const DeviceConfig& config, const RandomLineOptions& o, sc_time clock_period,
                                      const tlm_model::SequenceTiming& timing) {
    std::mt19937_64 rng(o.seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const tlm_model::ClockTimeline clock(clock_period);
    const long long max_pixels = std::min(o.max_pixels, config.max_pixels());
    // Offsets of START that put Start's active edge on a falling (index 0) or rising (1) clock edge.
    const tlm_model::LineTimes at_zero =
        tlm_model::line_times(sc_core::SC_ZERO_TIME, timing, config.variant.start_edge, clock, 1);
    const sc_time::value_type cycle = clock.cycle().value(), lead = at_zero.start_edge.value() % cycle;
    const sc_time edge_phase[2] = {sc_time::from_value((cycle - lead) % cycle),
                                   sc_time::from_value((cycle - lead + clock.half().value()) % cycle)};
    std::vector<TlmLine> lines;
    for (long long k = 0; k < o.count; ++k) {
        const ref::Vec3 na = random_unit(rng);
        ref::Vec3 nb = random_unit(rng);
        if (k % 4 == 3) nb = na + 0.01 * unit(rng) * random_unit(rng);
        const double log_n =
            std::log(double(o.min_pixels)) + unit(rng) * std::log(double(max_pixels) / double(o.min_pixels));
        const long long n = std::min(max_pixels, std::max(o.min_pixels, std::llround(std::exp(log_n))));
        TlmLine line{ref::setup_line(na, nb, n, config), {}, {}, {}, {}};
        switch (std::uniform_int_distribution<int>(0, 3)(rng)) {
            case 0: break;  // back to back: START as soon as 35 has fallen
            case 1: line.gap = picoseconds(rng, 3 * clock.cycle()); break;
            default: line.start_phase = Phase{clock.cycle(), edge_phase[k % 2]}; break;
        }
        if (unit(rng) < o.reset_fraction) {
            const long long strobes = line.setup.counter + 1;
            line.reset_after = picoseconds(rng, static_cast<double>(strobes + 2) * clock.cycle());
            // Half the resets land exactly on a clock edge: a rising one is also a strobe of 34.
            if (k % 2) line.reset_phase = Phase{clock.half(), sc_core::SC_ZERO_TIME};
        }
        lines.push_back(line);
    }
    return lines;
}

}  // namespace normgen::tb
