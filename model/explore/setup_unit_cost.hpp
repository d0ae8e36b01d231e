#pragma once
// The external unit's cost (docs/exploration.md, "Cost model"): what it takes to deliver
// `normals` exactly slerped normals every `period` pixels, at one pixel per clock. Model: one
// CORDIC rotation gives cos(t phi), sin(t phi) in W iterations (3 W-bit adders, 3 W-bit registers
// and a W-entry arctangent table of W bits); each normal then takes 6 W x W products and 3 sums on
// one time-shared multiplier and adder (6 clocks); N_A, N_K and the result are held in registers.
// Units are replicated when `period` clocks are too few.
#include "form.hpp"

namespace normgen::explore {

Cost setup_unit_cost(int width, long long normals, long long period);

}  // namespace normgen::explore
