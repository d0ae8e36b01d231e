#pragma once
// What a form needs its external set-up unit to deliver per line, and what a unit that does so
// costs and achieves (docs/setup-unit.md, "Cost model"): the interface between the forms, the
// width chooser and price_setup_unit (setup_unit_cost.hpp).

namespace normgen::explore {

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
    double k_phi_min_rad =
        0;    // coef_is_k: the smallest phi the k bound must cover (0: what the normals' guard bits give)
};
struct SetupUnitPrice {
    int guard_bits = 0;  // internal width = state_bits + guard_bits (F = max(W-2, C-1) + guard_bits fraction bits)
    double error_lsb = 0.5;  // the proven total error per code that the unit at these widths achieves
        // (above the request only where the double inputs' 2^-51 is the floor:
        // W above about 36 with psi_max = 179.9 degrees, about 44 with 1.5 rad)
    double cost_ge = 0;  // gate equivalents, priced with gate_cost.hpp's GatePrices
    long long clocks = 0;  // clocks per line set-up on one unit (overlapping the previous line; the latency)
    // Added:
    int frac_bits = 0;  // F
    int iterations = 0;  // N = F + 1
    long long units = 1;  // set-up units (for N(0), N(1), psi, phi, the coefficient) so that each has `pixels` clocks
    long long reload_engines = 0;  // for normals beyond N(0), N(1): rotation engines sharing the unit's directions
    bool reload_unrolled = false;  // the engines are unrolled N-stage rotators (else iterative cores)
    long long reload_clocks = 0;  // the further normals' work in clocks of one iterative engine, per line
    double k_phi_min_rad = 0;  // coef_is_k: error_lsb holds for phi >= this (0 otherwise)
};

// The bits of t < pixels, as the unit holds phi to F + L fraction bits (SetupNeeds::counter_bits 0).
inline int counter_bits_for(long long pixels) {
    int bits = 1;
    while (((pixels - 1) >> bits) != 0) ++bits;
    return bits;
}

}  // namespace normgen::explore
