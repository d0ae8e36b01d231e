#include "setup_unit_cost.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "setup_unit_bound.hpp"

namespace normgen::explore {

namespace {
long long ceil_div(long long a, long long b) { return (a + b - 1) / b; }
int bits_for(long long v) {  // bits of v >= 1
    int b = 0;
    while ((v >> b) != 0) ++b;
    return std::max(b, 1);
}
}  // namespace

Cost setup_unit_cost(int width, long long normals, long long period) {
    const long long w = width;
    const long long cordics = ceil_div(normals * w, period);
    const long long multipliers = ceil_div(normals * 6, period);
    Cost c;
    c.multipliers = static_cast<int>(multipliers);
    c.adders = static_cast<int>(3 * cordics + multipliers);
    c.multiplier_cells = multipliers * w * w;
    c.adder_bits = cordics * 3 * w + multipliers * w;
    c.register_bits = cordics * 3 * w + 6 * w + 3 * w;  // CORDIC state, N_A and N_K, the result
    c.table_bits = w * w;                               // arctangents, shared
    return c;
}

double SetupUnitItems::ge(const GatePrices& p) const {
    return p.adder_bit * static_cast<double>(adder_bits) + p.register_bit * static_cast<double>(register_bits) +
           p.mux_bit * static_cast<double>(mux_bits) + p.table_bit * static_cast<double>(table_bits);
}

// Words: F + 4 bits (|K|S|| < 4, sign); angles: F + 2 bits (|z| < 2).
SetupUnitItems cordic_core_items(int frac_bits, int iterations) {
    const long long word = frac_bits + 4, angle = frac_bits + 2, shift_levels = bits_for(iterations - 1);
    SetupUnitItems c;
    c.adder_bits = 2 * word + angle;
    c.register_bits = 2 * word + angle + shift_levels;  // x, y, z and the iteration count
    c.mux_bits = 2 * word * shift_levels + 2 * word + angle;  // two barrel shifters; load of x, y, z
    c.table_bits = iterations * angle;
    return c;
}

SetupUnitItems setup_unit_items(int frac_bits, int iterations, int counter_bits, int state_bits, int coef_bits) {
    const long long word = frac_bits + 4, angle = frac_bits + 2, l = counter_bits;
    SetupUnitItems c = cordic_core_items(frac_bits, iterations);
    // Restoring divider (S_i / K|S|, D'_i / K|D'|, 2 psi/2 / (n-1)): remainder, quotient, subtractor.
    c.adder_bits += word + 1;
    c.register_bits += (word + 1) + (frac_bits + l + 1) + bits_for(frac_bits + l);
    c.mux_bits += 2 * (word + 1);
    // Shift-add multiplier (times 1/K, t phi, sin^2): accumulator and multiplicand.
    c.adder_bits += word;
    c.register_bits += 2 * word + word;
    c.mux_bits += word;
    // Per-line registers: N_A, S / D' (the norm's operand), S^/K, D^/K, K|S|, K|D'|, psi/2, phi, e.
    c.register_bits += 3 * word + 3 * word + 6 * word + 2 * word + angle + (angle + l) + bits_for(frac_bits);
    // Block normalisation by one-bit shifts of D, the final rounding adder, the output registers.
    c.mux_bits += 3 * word;
    c.adder_bits += word;
    c.register_bits += 3LL * state_bits + coef_bits + 8;
    // Sequencer: a step counter and state (about 6 states).
    c.register_bits += 8;
    c.mux_bits += 6 * word;  // routing of the core's, divider's and multiplier's operands
    return c;
}

long long setup_unit_clocks(int frac_bits, int iterations, int counter_bits, bool coef_is_k, long long normals_per_line) {
    const long long f = frac_bits, n = iterations, l = counter_bits;
    const long long norm = 2 * n + f + 2;  // vectoring, times 1/K, vectoring
    long long clocks = 2 * norm + f        // K|S|, block shift of D (<= F), K|D'|
                       + n                 // psi/2
                       + (f + l + 2)       // phi
                       + 6 * (f + 2)       // S_i / K|S|, D'_i / K|D'|
                       + n + 1;            // cos phi, rounded
    if (coef_is_k) clocks += n + f + 2;    // sin(phi/2), squared, normalised
    // Each exact normal after N(0): t phi (L clocks) and three rotations, each rounded.
    clocks += std::max<long long>(normals_per_line - 1, 0) * (l + 3 * (n + 1));
    return clocks;
}

SetupUnitPrice price_setup_unit(const SetupNeeds& needs) {
    if (needs.state_bits < 2 || needs.coef_bits < 2 || needs.pixels < 2 || !(needs.error_lsb >= 0.5))
        throw std::invalid_argument("price_setup_unit: state_bits, coef_bits >= 2, pixels >= 2, error_lsb >= 0.5");
    const int l = needs.counter_bits > 0 ? needs.counter_bits : bits_for(needs.pixels - 1);
    // error_lsb = 0.5 asks for correct rounding, which no finite unit promises: 1/32 LSB beyond.
    const double excess = needs.error_lsb > 0.5 ? needs.error_lsb - 0.5 : 1.0 / 32;
    const int cos_width = needs.coef_is_k ? std::max(2, needs.state_bits) : needs.coef_bits;
    const int register_frac = std::max(needs.state_bits - 2, cos_width - 1);
    SetupUnitPrice price;
    price.guard_bits = -1;
    for (int g = 0; register_frac + g <= 200; ++g) {
        const ref::SetupUnitWidths w = ref::setup_unit_widths(register_frac, g, l);
        if (ref::setup_unit_excess_lsb(w, needs.state_bits, cos_width, needs.psi_max_rad) > excess) continue;
        price.guard_bits = g;
        price.frac_bits = w.frac_bits;
        price.iterations = w.iterations;
        price.error_lsb = 0.5 + ref::setup_unit_excess_lsb(w, needs.state_bits, cos_width, needs.psi_max_rad);
        if (needs.coef_is_k) price.k_phi_min_rad = ref::setup_unit_k_phi_min(w, needs.coef_bits, needs.psi_max_rad, excess);
        break;
    }
    if (price.guard_bits < 0) throw std::invalid_argument("price_setup_unit: no guard bits up to 200 meet the error");
    price.clocks = setup_unit_clocks(price.frac_bits, price.iterations, l, needs.coef_is_k, needs.normals_per_line);
    price.units = ceil_div(price.clocks, needs.pixels);
    const SetupUnitItems items = setup_unit_items(price.frac_bits, price.iterations, l, needs.state_bits,
                                                  needs.coef_bits + needs.coef_exp_bits);
    price.cost_ge = static_cast<double>(price.units) * items.ge();
    return price;
}

}  // namespace normgen::explore
