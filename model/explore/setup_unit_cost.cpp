#include <normgen/explore/setup_unit_cost.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <normgen/ref/setup_unit_bound.hpp>

namespace normgen::explore {

namespace {
long long ceil_div(long long a, long long b) { return (a + b - 1) / b; }
int bits_for(long long v) {  // bits of v >= 1
    int b = 0;
    while ((v >> b) != 0) ++b;
    return std::max(b, 1);
}
}  // namespace

double SetupUnitItems::ge(const GatePrices& p) const {
    // The arctangent ROM holds mostly one-hot codes (atan 2^-i ~ 2^-i): Yosys makes half a GE a bit of it.
    constexpr double rom_share = 0.5;
    return p.adder_bit * static_cast<double>(adder_bits) + p.register_bit * static_cast<double>(register_bits) +
           p.mux_bit * static_cast<double>(mux_bits) + rom_share * p.table_bit * static_cast<double>(table_bits);
}

namespace {
// The generated RTL's widths (model/rtl/setup_unit_verilog.cpp): words F + 4 bits (|x| < 8 in the
// angle pass), angles F + 4, phi F + L + 2, the divider's numerator max(2F + 2, F + L + 2).
struct RtlWidths {
    long long word, angle, phi, numerator, divisor, mul_a, mul_b, shift_levels, steps;
    RtlWidths(int f, int n, int l)
        : word(f + 4),
          angle(f + 4),
          phi(f + l + 2),
          numerator(std::max(2 * f + 2, f + l + 2)),
          divisor(std::max(f + 4, l)),
          mul_a(std::max(f + 1, l)),
          mul_b(std::max<long long>(f + 4, f + l + 2)),
          shift_levels(bits_for(n - 1)),
          steps(bits_for(100)) {}
};
}  // namespace

// x, y add/subtract (an adder and an XOR a bit), z; the registers behind their load multiplexers;
// two barrel shifters; the arctangent ROM.
SetupUnitItems cordic_core_items(int frac_bits, int iterations) {
    const RtlWidths r(frac_bits, iterations, 2);
    SetupUnitItems c;
    c.adder_bits = 2 * r.word + r.angle;
    c.mux_bits = 2 * r.word + r.angle + 2 * r.word * r.shift_levels;  // add/subtract selects, shifters
    c.register_bits = 2 * r.word + r.angle + r.shift_levels;
    c.mux_bits += 2 * r.word + r.angle;  // load
    c.table_bits = static_cast<long long>(iterations) * r.angle;
    return c;
}

SetupUnitItems divider_items(int frac_bits, int counter_bits) {
    const RtlWidths r(frac_bits, 2, counter_bits);
    SetupUnitItems c;
    c.adder_bits = 2 * (r.divisor + 2);  // the comparison and the subtraction
    c.register_bits = (r.divisor + 1) + r.phi + bits_for(r.phi);
    c.mux_bits = (r.divisor + 1) + r.phi;  // restore or take; load
    return c;
}

SetupUnitItems multiplier_items(int frac_bits, int counter_bits) {
    const RtlWidths r(frac_bits, 2, counter_bits);
    SetupUnitItems c;
    c.adder_bits = r.mul_b + 1;
    c.register_bits = r.mul_a + r.mul_b + bits_for(r.mul_a);
    c.mux_bits = r.mul_a + r.mul_b + r.mul_b;  // load; the addend's AND counted as a mux bit
    return c;
}

SetupUnitItems setup_unit_rtl_items(int frac_bits, int iterations, int counter_bits) {
    const RtlWidths r(frac_bits, iterations, counter_bits);
    SetupUnitItems c = cordic_core_items(frac_bits, iterations);
    for (const SetupUnitItems& block :
         {divider_items(frac_bits, counter_bits), multiplier_items(frac_bits, counter_bits)}) {
        c.adder_bits += block.adder_bits;
        c.register_bits += block.register_bits;
        c.mux_bits += block.mux_bits;
        c.table_bits += block.table_bits;
    }
    // The sequencer's registers: S, D, S^/K, D^/K, N(t) (3 words each), K|S|, K|D|, its shifted
    // copy, cos phi, sin(phi/2), the core's operands; theta, psi/2, z0; phi; the divider's and
    // multiplier's operands; e and its count, the step, the start flags.
    c.register_bits += 22 * r.word + 3 * r.angle + r.phi + r.numerator + r.divisor + r.mul_a + r.mul_b +
                       2 * bits_for(frac_bits) + r.steps + 6;
    // S = B + A, D = B - A; |S_i|, |D_i|; the quotients' signs; -D^/K; theta; three roundings of phi.
    c.adder_bits += 6 * r.word + 6 * r.word + 2 * r.word + 3 * r.word + r.angle + 3 * r.phi;
    // Operand selection: the core's x0, y0 (five sources each), z0 (three), the divider's and the
    // multiplier's (two), D's one-bit shift.
    c.mux_bits += 8 * r.word + 2 * r.angle + r.numerator + 2 * r.divisor + r.mul_a + r.mul_b + 3 * r.word;
    return c;
}

SetupUnitItems setup_unit_items(int frac_bits, int iterations, int counter_bits, int state_bits, int coef_bits) {
    SetupUnitItems c = setup_unit_rtl_items(frac_bits, iterations, counter_bits);
    // Beyond the generated RTL: the register rounding (one shared adder), the output codes, and
    // k's normalisation (a leading-one detector and a 2F-bit shifter, six levels).
    const long long word = frac_bits + 4;
    c.adder_bits += word;
    c.register_bits += 3LL * state_bits + coef_bits + 8;
    c.mux_bits += 2LL * frac_bits * bits_for(2 * frac_bits) + 2LL * frac_bits;
    return c;
}

SetupUnitItems unrolled_rotator_items(int frac_bits, int iterations) {
    const RtlWidths r(frac_bits, iterations, 2);
    SetupUnitItems c;  // per stage: x, y, z add/subtract and their pipeline registers; fixed shifts, constant angles
    c.adder_bits = static_cast<long long>(iterations) * (2 * r.word + r.angle);
    c.mux_bits = static_cast<long long>(iterations) * (2 * r.word + r.angle);
    c.register_bits = static_cast<long long>(iterations) * (2 * r.word + r.angle);
    return c;
}

long long setup_unit_clocks(int frac_bits, int iterations, int counter_bits, bool coef_is_k,
                            long long normals_per_line) {
    const RtlWidths r(frac_bits, iterations, counter_bits);
    // A block call: its start, a pause, its iterations and the clock that sees `done`.
    const long long cordic = iterations + 3, divide = r.phi + 3, multiply = r.mul_a + 3;
    // The generated sequencer (worst case e = F): two norms (vectoring, times 1/K, vectoring),
    // six directions, D's block shift there and back, psi/2, phi, cos phi, sin(phi/2), N(1).
    long long clocks = 4 * cordic + 2 * multiply + 6 * divide + 2 * frac_bits + 5 + cordic + divide + 2 * cordic +
                       multiply + 3 * cordic;
    clocks += 4;                             // rounding N(1) and cos phi into their registers
    if (coef_is_k) clocks += multiply + 2;  // sin^2, normalised and rounded
    // Each further exact normal (restart's reloads, slerp): t phi, three rotations, three roundings.
    clocks += std::max<long long>(normals_per_line - 2, 0) * (multiply + 3 * cordic + 3);
    return clocks;
}

SetupUnitPrice price_setup_unit(const SetupNeeds& needs) {
    if (needs.state_bits < 2 || needs.coef_bits < 2 || needs.pixels < 2 || !(needs.error_lsb >= 0.5))
        throw std::invalid_argument("price_setup_unit: state_bits, coef_bits >= 2, pixels >= 2, error_lsb >= 0.5");
    const int l = needs.counter_bits > 0 ? needs.counter_bits : counter_bits_for(needs.pixels);
    // error_lsb = 0.5 asks for correct rounding, which no finite unit promises: 1/32 LSB beyond.
    const double excess = needs.error_lsb > 0.5 ? needs.error_lsb - 0.5 : 1.0 / 32;
    // The unit's F covers both registers; for k, its cos phi is internal and the bound only conservative.
    const int cos_width = needs.coef_bits;
    const int register_frac = std::max(needs.state_bits - 2, cos_width - 1);
    const auto excess_at = [&](int g) {
        return ref::setup_unit_excess_lsb(ref::setup_unit_widths(register_frac, g, l), needs.state_bits, cos_width,
                                          needs.psi_max_rad);
    };
    const auto meets = [&](int g) {
        if (excess_at(g) > excess) return false;
        return !(needs.coef_is_k && needs.k_phi_min_rad > 0 &&
                 ref::setup_unit_k_phi_min(ref::setup_unit_widths(register_frac, g, l), needs.coef_bits,
                                           needs.psi_max_rad, excess) > needs.k_phi_min_rad);
    };
    constexpr int max_frac = 200;
    int g = 0;
    while (register_frac + g < max_frac && !meets(g)) ++g;
    if (!meets(g)) {
        // The double inputs' own error (2^-51) is the floor: near psi = 180 degrees at W above
        // about 34 no guard bits reach the request. The fewest within 1 % of that floor, and the
        // error it proves, above the request.
        const double floor = excess_at(max_frac - register_frac);
        g = 0;
        while (register_frac + g < max_frac && excess_at(g) > 1.01 * floor) ++g;
    }
    const ref::SetupUnitWidths w = ref::setup_unit_widths(register_frac, g, l);
    SetupUnitPrice price;
    price.guard_bits = g;
    price.frac_bits = w.frac_bits;
    price.iterations = w.iterations;
    price.error_lsb = 0.5 + excess_at(g);
    if (needs.coef_is_k) price.k_phi_min_rad = ref::setup_unit_k_phi_min(w, needs.coef_bits, needs.psi_max_rad, excess);
    // One unit does the line's set-up (psi, phi, the directions, N(0), N(1), the coefficient);
    // further exact normals (restart's reloads, slerp's pixels) go to rotation engines.
    const long long base_clocks = setup_unit_clocks(price.frac_bits, price.iterations, l, needs.coef_is_k, 2);
    price.clocks = base_clocks;
    price.reload_clocks =
        setup_unit_clocks(price.frac_bits, price.iterations, l, needs.coef_is_k, needs.normals_per_line) - base_clocks;
    price.units = ceil_div(base_clocks, needs.pixels);
    const SetupUnitItems items =
        setup_unit_items(price.frac_bits, price.iterations, l, needs.state_bits, needs.coef_bits + needs.coef_exp_bits);
    price.cost_ge = static_cast<double>(price.units) * items.ge();
    const long long extra = std::max<long long>(needs.normals_per_line - 2, 0);
    if (extra > 0) {
        const long long per_normal = price.reload_clocks / extra;
        // Iterative engines (the calibrated core and multiplier, the normal's three words), or
        // unrolled N-stage rotators at one rotation a clock, whichever is cheaper.
        const long long iterative = ceil_div(extra * per_normal, needs.pixels);
        const double iterative_ge = static_cast<double>(iterative) *
                                    (cordic_core_items(price.frac_bits, price.iterations).ge() +
                                     multiplier_items(price.frac_bits, l).ge() + 3 * 8.0 * (price.frac_bits + 4));
        const long long unrolled = ceil_div(3 * extra, needs.pixels);
        // t phi by accumulation (exactly the product: t phi_fine held with F + 2L + 2 bits), one adder.
        const GatePrices prices;
        const double accumulator_ge = (prices.adder_bit + prices.register_bit) * (price.frac_bits + 2 * l + 2);
        const double unrolled_ge =
            static_cast<double>(unrolled) * unrolled_rotator_items(price.frac_bits, price.iterations).ge() +
            accumulator_ge;
        price.reload_engines = unrolled_ge < iterative_ge ? unrolled : iterative;
        price.reload_unrolled = unrolled_ge < iterative_ge;
        price.cost_ge += std::min(iterative_ge, unrolled_ge);
    }
    return price;
}

}  // namespace normgen::explore
