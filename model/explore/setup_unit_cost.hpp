#pragma once
// The external unit's cost (docs/setup-unit.md, "Cost model").
//
// price_setup_unit: the model of the bit-accurate unit ref::SetupUnit, one sequential unit (a
// CORDIC core with barrel shifters and an arctangent ROM, a restoring divider, a shift-add
// multiplier, the per-line registers), priced item by item with GatePrices and replicated when
// one unit needs more clocks than a line of `pixels` gives it; exact normals beyond N(0), N(1)
// on rotation engines (iterative cores or unrolled rotators, the cheaper).
#include <normgen/explore/form.hpp>
#include <normgen/explore/gate_cost.hpp>
#include <normgen/explore/setup_needs.hpp>

namespace normgen::explore {

SetupUnitPrice price_setup_unit(const SetupNeeds& needs);

// One unit's items at F fraction bits, N iterations and L counter bits: what the formula prices
// and what tools/synth_setup.py checks against Yosys on the generated Verilog.
struct SetupUnitItems {
    long long adder_bits = 0;
    long long register_bits = 0;
    long long mux_bits = 0;      // barrel shifters and operand selection, 2:1 multiplexer bits
    long long table_bits = 0;    // arctangent ROM
    double ge(const GatePrices& prices = {}) const;
};
SetupUnitItems setup_unit_items(int frac_bits, int iterations, int counter_bits, int state_bits, int coef_bits);
// What model/rtl/setup_unit_verilog generates (module setup_unit), and its three blocks.
SetupUnitItems setup_unit_rtl_items(int frac_bits, int iterations, int counter_bits);
SetupUnitItems cordic_core_items(int frac_bits, int iterations);
SetupUnitItems divider_items(int frac_bits, int counter_bits);
SetupUnitItems multiplier_items(int frac_bits, int counter_bits);
// An unrolled rotation CORDIC, one rotation a clock (not generated: priced from the core's items).
SetupUnitItems unrolled_rotator_items(int frac_bits, int iterations);
long long setup_unit_clocks(int frac_bits, int iterations, int counter_bits, bool coef_is_k,
                            long long normals_per_line);

}  // namespace normgen::explore
