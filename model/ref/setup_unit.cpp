#include <normgen/ref/setup_unit.hpp>

#include <quadmath.h>

#include <algorithm>
#include <stdexcept>
#include <string>

#include <normgen/ref/input_error.hpp>
#include <normgen/ref/setup_unit_bound.hpp>

namespace normgen::ref {

namespace {
wide_t abs_wide(wide_t v) { return v < 0 ? -v : v; }

wide_t quantize_input(double v, int frac_bits) {
    return static_cast<wide_t>(roundq(ldexpq(static_cast<__float128>(v), frac_bits)));
}

// K |v| of a 3-vector: vectoring on (|x|, |y|), times 1/K (the constant multiplier), then
// vectoring with |z|, so both passes' gains give one K.
wide_t norm3(const std::array<wide_t, 3>& v, const cordic::Table& t) {
    const wide_t p = cordic::vectorize({abs_wide(v[0]), abs_wide(v[1])}, t).norm;
    const wide_t rho = (p * t.inverse_gain) >> t.frac_bits;
    return cordic::vectorize({rho, abs_wide(v[2])}, t).norm;
}

// Quotient n / d with F fraction bits, truncated toward zero (a restoring divider on magnitudes).
wide_t divide(wide_t n, wide_t d, int frac_bits) { return (n * (wide_t{1} << frac_bits)) / d; }
}  // namespace

SetupUnitWidths setup_unit_widths(int register_frac_bits, int guard_bits, int counter_bits) {
    SetupUnitWidths w;
    w.frac_bits = register_frac_bits + guard_bits;
    w.iterations = w.frac_bits + 1;
    w.phi_bits = counter_bits;
    return w;
}

code_t round_to_register(wide_t value, int from_frac_bits, int to_frac_bits, code_t min_code, code_t max_code) {
    const int shift = from_frac_bits - to_frac_bits;
    wide_t magnitude = abs_wide(value);
    if (shift > 0) magnitude = (magnitude + (wide_t{1} << (shift - 1))) >> shift;
    else magnitude <<= -shift;
    const wide_t code = value < 0 ? -magnitude : magnitude;
    return static_cast<code_t>(std::clamp<wide_t>(code, min_code, max_code));
}

SetupUnit::SetupUnit(Vec3 na, Vec3 nb, long long pixels, SetupUnitWidths widths)
    : w_(widths), table_(&cordic::cached_table(widths.frac_bits, widths.iterations)), pixels_(pixels) {
    if (pixels < 2 || w_.phi_bits < 1 || w_.phi_bits > 32 || pixels - 1 >= (1LL << w_.phi_bits))
        throw std::invalid_argument("set-up unit: pixels must be in [2, 2^L]");
    const int f = w_.frac_bits;
    std::array<wide_t, 3> s{}, d{};
    for (int i = 0; i < 3; ++i) {
        a_[i] = quantize_input(component(na, i), f);
        b_[i] = quantize_input(component(nb, i), f);
        s[i] = b_[i] + a_[i];
        d[i] = b_[i] - a_[i];
    }
    const wide_t s_norm = norm3(s, *table_);
    for (int i = 0; i < 3; ++i) s_dir_[i] = divide(s[i], s_norm, f);
    const wide_t d_max = std::max({abs_wide(d[0]), abs_wide(d[1]), abs_wide(d[2])});
    parallel_ = d_max == 0;
    if (parallel_) return;
    // Block normalisation: the largest |D'_i| in [1/2, 1), an exact left shift.
    int e = 0;
    while ((d_max << (e + 1)) < (wide_t{1} << f)) ++e;
    std::array<wide_t, 3> d_scaled{};
    for (int i = 0; i < 3; ++i) d_scaled[i] = d[i] * (wide_t{1} << e);
    const wide_t d_norm = norm3(d_scaled, *table_);
    for (int i = 0; i < 3; ++i) d_dir_[i] = divide(d_scaled[i], d_norm, f);
    half_psi_ = cordic::vectorize({s_norm, d_norm >> e}, *table_).angle;
    // phi = 2 (psi/2) / (n - 1) with F + L fraction bits, truncated (half_psi_ >= 0).
    phi_fine_ = (half_psi_ * (wide_t{2} << w_.phi_bits)) / (pixels - 1);
}

wide_t SetupUnit::cos_phi_value() const {
    const wide_t phi = (phi_fine_ + (wide_t{1} << (w_.phi_bits - 1))) >> w_.phi_bits;
    return cordic::rotate({table_->inverse_gain, 0}, phi, *table_).x;
}

wide_t SetupUnit::sin_half_phi_value() const {
    const wide_t half_phi = (phi_fine_ + (wide_t{1} << w_.phi_bits)) >> (w_.phi_bits + 1);
    return cordic::rotate({table_->inverse_gain, 0}, half_phi, *table_).y;
}

wide_t SetupUnit::normal_value(long long t, int i) const {
    if (parallel_) return a_[i];
    const wide_t t_phi = (static_cast<wide_t>(t) * phi_fine_ + (wide_t{1} << (w_.phi_bits - 1))) >> w_.phi_bits;
    return cordic::rotate({s_dir_[i], -d_dir_[i]}, t_phi - half_psi_, *table_).x;
}

std::array<code_t, 3> SetupUnit::normal(long long t, int frac_bits, code_t min_code, code_t max_code) const {
    std::array<code_t, 3> codes{};
    for (int i = 0; i < 3; ++i) {
        // N(0) is N_A itself: its quantised input, rounded into the register.
        const wide_t v = t == 0 ? a_[i] : normal_value(t, i);
        codes[i] = round_to_register(v, w_.frac_bits, frac_bits, min_code, max_code);
    }
    return codes;
}

code_t SetupUnit::cos_code(int cos_frac_bits, code_t max_code) const {
    return round_to_register(cos_phi_value(), w_.frac_bits, cos_frac_bits, 0, max_code);
}

UnitCoefficient SetupUnit::coefficient_k(int cos_width, int exponent_limit) const {
    const wide_t s = sin_half_phi_value();
    if (s <= 0) return {0, cos_width - 1};
    const wide_t k = 4 * s * s;  // 2F fraction bits, exact
    int top = 0;                 // bit length of k
    while ((k >> top) != 0) ++top;
    // k = m 2^-(2F) with m in [2^(top-1), 2^top): keep C significant bits.
    int frac_bits = cos_width - (top - 2 * w_.frac_bits);
    if (frac_bits >= exponent_limit) return {0, cos_width - 1};
    const int shift = 2 * w_.frac_bits - frac_bits;  // > 0 since top > C for F >= C
    wide_t mantissa = shift > 0 ? (k + (wide_t{1} << (shift - 1))) >> shift : k << -shift;
    if (mantissa >> cos_width) {  // rounded up to 2^C: one bit less of fraction
        mantissa >>= 1;
        --frac_bits;
    }
    return {static_cast<code_t>(mantissa), frac_bits};
}

int resolve_guard_bits(int guard_bits, const ArithConfig& arith, int counter_bits) {
    if (guard_bits != setup_auto_guard_bits) return guard_bits;
    return setup_guard_bits(arith.width, arith.cos_width, counter_bits, default_psi_max_rad, 1.0 / 32);
}

SetupUnit setup_unit_for(const LineSetup& setup, const ArithConfig& arith, int counter_bits, int guard_bits) {
    const int register_frac = std::max(arith.frac_bits(), arith.cos_frac_bits());
    const int resolved = resolve_guard_bits(guard_bits, arith, counter_bits);
    const std::string at = " at W=" + std::to_string(arith.width) + ", C=" + std::to_string(arith.cos_width) +
                           " (the set-up unit model holds at most " + std::to_string(cordic::max_frac_bits) +
                           " fraction bits)";
    if (resolved < 0 || register_frac + resolved > cordic::max_frac_bits) {
        const std::string range = "[0, " + std::to_string(cordic::max_frac_bits - register_frac) + "]";
        if (guard_bits == setup_auto_guard_bits && resolved < 0)
            throw FieldError(
                {"setup_guard_bits"},
                "setup_guard_bits: no guard bits give the default 1/32 LSB at W=" + std::to_string(arith.width) +
                    ", C=" + std::to_string(arith.cos_width) +
                    " (the double inputs' own error is the floor, docs/setup-unit.md); give it a value in " + range);
        if (guard_bits == setup_auto_guard_bits)
            throw FieldError({"setup_guard_bits"}, "setup_guard_bits: the default (1/32 LSB) needs " +
                                                       std::to_string(resolved) + at + "; give it a value in " + range);
        throw FieldError({"setup_guard_bits"},
                         "setup_guard_bits must be in " + range + at + ", got " + std::to_string(guard_bits));
    }
    return SetupUnit(setup.na, setup.nb, setup.pixels, setup_unit_widths(register_frac, resolved, counter_bits));
}

void load_from_setup_unit(LineSetup& setup, const DeviceConfig& config, int guard_bits) {
    const ArithConfig& a = config.arith;
    const SetupUnit unit = setup_unit_for(setup, a, config.counter_width, guard_bits);
    guard_bits = unit.widths().frac_bits - std::max(a.frac_bits(), a.cos_frac_bits());
    setup.n0 = unit.normal(0, a.frac_bits(), a.min_code(), a.max_code());
    setup.n1 = unit.normal(1, a.frac_bits(), a.min_code(), a.max_code());
    setup.cos_code = unit.cos_code(a.cos_frac_bits(), a.cos_max_code());
    setup.device_guard_bits = guard_bits;
    setup.device_frac_bits = unit.widths().frac_bits;
}

}  // namespace normgen::ref
