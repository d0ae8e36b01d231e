#pragma once
// Synthesisable Verilog of the external set-up unit (ref::SetupUnit, docs/setup-unit.md): a
// sequencer driving one CORDIC core (barrel shifters, arctangent ROM), a restoring divider and a
// shift-add multiplier. Its outputs are the unit's F-bit values before the register rounding:
// psi/2, phi (F + L fraction bits), cos phi, sin(phi/2) and N(t) for the requested t.
#include <string>

#include <normgen/ref/setup_unit.hpp>

namespace normgen::rtl {

// Module `setup_unit` and its three blocks, for `widths` (F >= 4, L >= 2).
std::string setup_unit_verilog(const ref::SetupUnitWidths& widths);

}  // namespace normgen::rtl
