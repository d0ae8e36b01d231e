#pragma once
// A configuration's datapath in gate equivalents (GE, one 2-input NAND), for "cheapest"
// (docs/exploration.md, "Cost model"). Algorithm-level: array multipliers, ripple adders,
// registers, tables and shifters by their bit counts; the pixel counter, common to all, is left out.
#include "form.hpp"

namespace normgen::explore {

struct GatePrices {
    double multiplier_cell = 7;  // AND2 partial product (1.5) + full adder (5.5)
    double adder_bit = 5.5;      // one full adder
    double register_bit = 6;     // D flip-flop with load enable
    double table_bit = 1;        // ROM as synthesised logic, roughly
    double mux_bit = 2.5;        // 2:1 multiplexer
};

// The datapath's items at `prices`, plus the extra external-unit cost the form already carries.
double cost_ge(const Cost& cost, const GatePrices& prices = {});

}  // namespace normgen::explore
