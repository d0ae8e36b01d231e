#pragma once
// The clock, quantum, delays and timing-check limits of `run` and `compare` from their options
// (--clock-ns, --quantum-ns, --delays, --delay, --timing-limits; docs/timing.md).
#include <systemc>

#include "run/option_values.hpp"
#include "run/run_request.hpp"

namespace normgen::tb {

// --clock-ns: a period in (0, 1e9] ns that is a whole number of 2 ps, so both half periods of
// clock 32 are whole 1 ps resolution units (otherwise the simulated clock differs from the one asked).
double parse_clock_ns(const OptionValues& options);

// The clock of `run`: --clock-ns if given; with non-zero delays and no --clock-ns, the shortest
// period the device's clocked paths allow (tb::clocked_paths, docs/timing.md), rounded up to
// whole ns; else 100 ns.
double run_clock_ns(const OptionValues& options, int width);
// --quantum-ns: the initiator's global quantum, at least the 1 ps resolution.
sc_core::sc_time parse_quantum(const OptionValues& options);

// The run's delays and timing-check limits.
void apply_delay_options(const OptionValues& options, int width, tb::RunRequest& run);

}  // namespace normgen::tb
