#pragma once
// A configuration's datapath in gate equivalents (GE, one 2-input NAND), for "cheapest"
// (docs/exploration.md, "Cost model"). Algorithm-level: array multipliers, ripple adders,
// registers, tables and shifters by their bit counts; the pixel counter, common to all, is left out.
#include <normgen/explore/form.hpp>

namespace normgen::explore {

// Calibrated against Yosys on the generated Verilog of the patent's device (docs/rtl.md: within
// 7 % at six configurations, W = C = 8 .. 24).
struct GatePrices {
    double multiplier_cell = 8.3;  // AND2 partial product + full adder, as synthesised (7.6 at 8x8, 8.4 at 24x24)
    double adder_bit = 5.5;        // one full adder
    double register_bit = 8;       // D flip-flop (5.67) behind its load multiplexer 44/47 (2.33)
    double table_bit = 1;        // ROM as synthesised logic, roughly
    double mux_bit = 2.5;        // 2:1 multiplexer
};

// The datapath's items at `prices`, plus the extra external-unit cost the form already carries.
double cost_ge(const Cost& cost, const GatePrices& prices = {});

}  // namespace normgen::explore
