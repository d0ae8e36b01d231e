#pragma once
// The clock and quantum of `run` and `compare` from their options (--clock-ns, --quantum-ns;
// docs/timing.md).
#include <systemc>

#include <optional>
#include <string>

#include "app/common/option.hpp"

namespace normgen::tb {

// --clock-ns and --quantum-ns, declared with the range and default above and the command's own help.
cli::NumberOption clock_ns_declaration(const std::string& help);
cli::NumberOption quantum_ns_declaration(const std::string& help);

// --clock-ns (given, else its default; checked in (0, 1e9] as parsed): a whole number of 2 ps, so
// both half periods of clock 32 are whole 1 ps resolution units (otherwise the simulated clock
// differs from the one asked).
double clock_ns(const std::optional<double>& given);

// --quantum-ns (checked in (0, 1e9] as parsed): the initiator's global quantum, at least the 1 ps resolution.
sc_core::sc_time quantum(double ns);

}  // namespace normgen::tb
