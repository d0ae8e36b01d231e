#pragma once
// `normgen run` options for propagation delays and timing checks (docs/timing.md):
//   --delays zero|typical          the profile (zero: cycle view; typical: 74LS parts)
//   --delay TYPE=TIME[,...]        per-block-type overrides, e.g. gate=10ns,multiplier=60ns
//   --timing-limits KEY=TIME[,...] set-up / hold windows and the glitch threshold
#include <string>

#include "command_line.hpp"
#include "run_request.hpp"

namespace normgen::cli {

void add_delay_options(CommandLine& c);

// --clock-ns: a period in (0, 1e9] ns that is a whole number of 2 ps, so both half periods of
// clock 32 are whole 1 ps resolution units (otherwise the simulated clock differs from the one asked).
double parse_clock_ns(const CommandLine& options);

// The clock of `run`: --clock-ns if given; with non-zero delays and no --clock-ns, the shortest
// period the device's clocked paths allow (tb::clocked_paths, docs/timing.md), rounded up to
// whole ns; else 100 ns.
double run_clock_ns(const CommandLine& options, int width);
// --quantum-ns: the initiator's global quantum, at least the 1 ps resolution.
sc_core::sc_time parse_quantum(const CommandLine& options);

// The run's delays and timing-check limits.
void apply_delay_options(const CommandLine& options, int width, tb::RunRequest& run);

}  // namespace normgen::cli
