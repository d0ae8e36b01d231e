#pragma once
// The clock and quantum of `run` and `compare` from their options (--clock-ns, --quantum-ns;
// docs/timing.md).
#include <systemc>

#include "app/common/option_values.hpp"

namespace normgen::tb {

// --clock-ns: a period in (0, 1e9] ns that is a whole number of 2 ps, so both half periods of
// clock 32 are whole 1 ps resolution units (otherwise the simulated clock differs from the one asked).
double parse_clock_ns(const OptionValues& options);

// --quantum-ns: the initiator's global quantum, at least the 1 ps resolution.
sc_core::sc_time parse_quantum(const OptionValues& options);

}  // namespace normgen::tb
