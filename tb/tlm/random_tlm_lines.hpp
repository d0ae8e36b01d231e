#pragma once
// Seeded random lines for the TLM test sequence: unit pairs (a quarter near-parallel), pixel
// counts log-uniform in [min, max], idle gaps of every kind (none, random to the picosecond,
// and Start's active edge exactly on a falling or a rising clock edge), and a few lines reset
// mid-way at random or edge-aligned times.
#include <vector>

#include "tlm/line_initiator.hpp"
#include <normgen/tlm/line_timing.hpp>

namespace normgen::tb {

struct RandomLineOptions {
    unsigned long long seed = 1;
    long long count = 100;
    long long min_pixels = 3, max_pixels = 1024;
    double reset_fraction = 0.05;  // lines that get a RESET mid-way
};

std::vector<TlmLine> random_tlm_lines(const DeviceConfig& config, const RandomLineOptions& options,
                                      sc_core::sc_time clock_period, const tlm_model::SequenceTiming& timing = {});

}  // namespace normgen::tb
