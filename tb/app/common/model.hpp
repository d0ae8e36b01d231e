#pragma once
// The SystemC model a command runs its lines through: `run` takes pin, tlm or rtl; `render` pin or
// tlm (no model: the reference arithmetic); `compare` the TLM model against the pin-level one.
// rtl: the generated Verilog, Verilated, in the pin-level testbench's device slot (docs/rtl.md).
#include <optional>
#include <string>

#include "sim/simulated_model.hpp"

namespace normgen::tb {

// "pin", "tlm", "rtl" as the model; anything else nullopt (each command words its own error).
std::optional<Model> model_named(const std::string& name);
const char* to_string(Model model);

// Which models are a device on pins (a VCD of pins, the delays in the report): pin and rtl.
bool has_pins(Model model);
// The one place that says which models take propagation delays and timing-check limits: pin only
// (the TLM model has no pins, the Verilated device zero delays).
bool takes_delays(Model model);
// Why `model` takes none, for the error that refuses them.
const char* why_no_delays(Model model);

}  // namespace normgen::tb
