#pragma once
// The external unit's cost (docs/setup-unit.md, "Cost model").
//
// setup_unit_cost: the earlier rough model (one CORDIC rotation and six products per exact
// normal), still what RestartForm::cost and SlerpForm::cost charge.
//
// price_setup_unit: the model of the bit-accurate unit ref::SetupUnit, one sequential unit (a
// CORDIC core with barrel shifters and an arctangent ROM, a restoring divider, a shift-add
// multiplier, the per-line registers), priced item by item with GatePrices and replicated when
// one unit needs more clocks than a line of `pixels` gives it; exact normals beyond N(0), N(1)
// on rotation engines (iterative cores or unrolled rotators, the cheaper).
#include "form.hpp"
#include "gate_cost.hpp"

namespace normgen::explore {

Cost setup_unit_cost(int width, long long normals, long long period);

// What a form needs its external unit to deliver for one line.
struct SetupNeeds {
    int state_bits = 0;          // W of the normals it loads (N(0), N(1), reloads)
    int coef_bits = 0;           // significant bits of the coefficient (cos phi: C; reinsch k: C)
    int coef_exp_bits = 0;       // exponent bits of the coefficient, 0 for fixed point (reinsch: 7)
    bool coef_is_k = false;      // the coefficient is k = 4 sin^2(phi/2) (reinsch forms), else cos phi
    long long normals_per_line = 2;  // exact normals per line: 2, or 2 per restart segment, or n for slerp
    // The longest span n. Assumption: the unit computes line j+1's set-up while the device draws
    // line j, so it has `pixels` clocks per line; shorter spans make the device wait for the unit.
    long long pixels = 0;
    double error_lsb = 0.5;      // the requested total error per delivered code, LSB (>= 0.5; 1 = faithful)
    // Added: the domain the error is proven on. psi near 180 degrees costs guard bits (the plane of
    // interpolation is ill-conditioned there), and k is relative, so proven for phi >= k_phi_min_rad.
    double psi_max_rad = 179.9 * 3.14159265358979323846 / 180;
    int counter_bits = 0;        // L: bits of t (0: the bits of pixels - 1)
    double k_phi_min_rad = 0;    // coef_is_k: the smallest phi the k bound must cover (0: what the normals' guard bits give)
};
struct SetupUnitPrice {
    int guard_bits = 0;          // internal width = state_bits + guard_bits (F = max(W-2, C-1) + guard_bits fraction bits)
    double error_lsb = 0.5;      // the proven total error per code that the unit at these widths achieves
                                 // (above the request only where the double inputs' 2^-51 is the floor:
                                 // W above about 36 with psi_max = 179.9 degrees, about 44 with 1.5 rad)
    double cost_ge = 0;          // gate equivalents, priced with gate_cost.hpp's GatePrices
    long long clocks = 0;        // clocks per line set-up on one unit (overlapping the previous line; the latency)
    // Added:
    int frac_bits = 0;           // F
    int iterations = 0;          // N = F + 1
    long long units = 1;         // set-up units (for N(0), N(1), psi, phi, the coefficient) so that each has `pixels` clocks
    long long reload_engines = 0;  // for normals beyond N(0), N(1): rotation engines sharing the unit's directions
    bool reload_unrolled = false;  // the engines are unrolled N-stage rotators (else iterative cores)
    long long reload_clocks = 0;   // the further normals' work in clocks of one iterative engine, per line
    double k_phi_min_rad = 0;    // coef_is_k: error_lsb holds for phi >= this (0 otherwise)
};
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
long long setup_unit_clocks(int frac_bits, int iterations, int counter_bits, bool coef_is_k, long long normals_per_line);

}  // namespace normgen::explore
