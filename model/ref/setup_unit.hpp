#pragma once
// A bit-accurate model of the external set-up unit (docs/setup-unit.md): from unit N_A, N_B and
// the pixel count n it computes in F-fraction-bit fixed point, on one CORDIC core, a divider and
// a constant multiplier, what the device is loaded with:
//   S = N_A + N_B, D = N_B - N_A (orthogonal, |S| = 2 cos(psi/2), |D| = 2 sin(psi/2));
//   K|S|, K|D'| by vectoring (D' = D 2^e, block-normalised so that its direction keeps F bits);
//   psi/2 = atan2(|D|, |S|) by vectoring; phi = psi/(n-1) by division, with L extra bits;
//   cos phi, sin(phi/2) by rotation; N(t) = S^ cos(theta) + D^ sin(theta), theta = t phi - psi/2,
//   one rotation per component of (S_i / K|S|, -D'_i / K|D'|).
// Every code is the unit's F-bit value rounded to nearest into its register.
#include <array>

#include <normgen/ref/cordic.hpp>
#include <normgen/ref/device_config.hpp>
#include <normgen/ref/line_setup.hpp>
#include <normgen/ref/vec3.hpp>

namespace normgen::ref {

struct SetupUnitWidths {
    int frac_bits = 0;    // F
    int iterations = 0;   // N
    int phi_bits = 0;     // L: phi is held with F + L fraction bits, t < 2^L (the counter's width)
};

// F = max(register fraction bits) + guard_bits, N = F + 1 (docs/setup-unit.md).
SetupUnitWidths setup_unit_widths(int register_frac_bits, int guard_bits, int counter_bits);

// k = 4 sin^2(phi/2) as C significant bits: mantissa in [2^(C-1), 2^C) (or 0) times 2^-frac_bits.
struct UnitCoefficient {
    code_t mantissa = 0;
    int frac_bits = 0;
};

class SetupUnit {
public:
    // na, nb of unit length (the caller normalises), pixels >= 2, pixels - 1 < 2^L.
    SetupUnit(Vec3 na, Vec3 nb, long long pixels, SetupUnitWidths widths);

    bool parallel() const { return parallel_; }       // D quantised to zero: psi = 0
    wide_t half_psi() const { return half_psi_; }     // psi/2, F fraction bits
    wide_t phi_fine() const { return phi_fine_; }     // phi, F + L fraction bits
    const SetupUnitWidths& widths() const { return w_; }
    const std::array<wide_t, 3>& input_a() const { return a_; }  // N_A, N_B as quantised at the input
    const std::array<wide_t, 3>& input_b() const { return b_; }

    // The F-bit unit values, before the register rounding.
    wide_t cos_phi_value() const;
    wide_t sin_half_phi_value() const;
    wide_t normal_value(long long t, int component) const;  // N(t)_i, 0 <= t < n

    // Register codes: nearest (ties away from zero), saturated as ref::quantize saturates.
    std::array<code_t, 3> normal(long long t, int frac_bits, code_t min_code, code_t max_code) const;
    code_t cos_code(int cos_frac_bits, code_t max_code) const;
    // The Reinsch coefficient; k = 0 when its frac_bits would reach exponent_limit (as the
    // exponent register of the Reinsch forms overflows).
    UnitCoefficient coefficient_k(int cos_width, int exponent_limit) const;

private:
    SetupUnitWidths w_;
    const cordic::Table* table_;
    long long pixels_ = 0;
    bool parallel_ = false;
    std::array<wide_t, 3> a_{}, b_{};     // N_A, N_B quantised
    std::array<wide_t, 3> s_dir_{}, d_dir_{};  // S_i / K|S| and D'_i / K|D'| (F bits)
    wide_t half_psi_ = 0, phi_fine_ = 0;
};

// --setup device: the codes of `setup` (n0, n1, cos_code) replaced by the unit's at
// F = max(W-2, C-1) + guard_bits, L = the counter's width; marks setup.device_guard_bits.
// Throws FieldError (setup_guard_bits) when F exceeds cordic::max_frac_bits.
void load_from_setup_unit(LineSetup& setup, const DeviceConfig& config, int guard_bits);
// setup_guard_bits(W, C, counter_bits, default_psi_max_rad, 1/32) for setup_auto_guard_bits, else guard_bits.
int resolve_guard_bits(int guard_bits, const ArithConfig& arith, int counter_bits);
// The unit of a set-up for `arith`; guard_bits may be setup_auto_guard_bits.
SetupUnit setup_unit_for(const LineSetup& setup, const ArithConfig& arith, int counter_bits, int guard_bits);

// Nearest code with `to` fraction bits of an F-bit value (ties away from zero), saturated.
code_t round_to_register(wide_t value, int from_frac_bits, int to_frac_bits, code_t min_code, code_t max_code);

}  // namespace normgen::ref
