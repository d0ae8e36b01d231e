#pragma once
// The proven error of the external set-up unit (docs/setup-unit.md, "Error analysis"): absolute
// errors of its F-bit values against the exact slerp of the unit inputs, before the register
// rounding, for every line with n >= 3 pixels and psi <= psi_max.
#include <normgen/ref/setup_unit.hpp>

namespace normgen::ref {

struct SetupUnitErrors {
    double half_psi = 0;      // |psi/2 - exact|, radians
    double phi = 0;           // |phi as rotated - psi/(n-1)|
    double cos_phi = 0;       // |cos phi value - cos phi|
    double sin_half_phi = 0;  // |sin(phi/2) value - sin(phi/2)|
    double normal = 0;        // |N(t)_i value - ideal(t)_i|, every t, i
};
SetupUnitErrors setup_unit_errors(const SetupUnitWidths& widths, double psi_max_rad);

// Beyond the 0.5 LSB of the final rounding, what a code can be off: max over N(0), N(1), any
// N(t) (restart reloads) in W-bit registers (W - 2 fraction bits) and cos phi in C bits.
double setup_unit_excess_lsb(const SetupUnitWidths& widths, int width, int cos_width, double psi_max_rad);
// The same for k = 4 sin^2(phi/2) with C significant bits, on lines with phi >= phi_min_rad
// (relative accuracy; infinite when phi_min_rad is too small for the unit's F).
double setup_unit_k_excess_lsb(const SetupUnitWidths& widths, int cos_width, double psi_max_rad, double phi_min_rad);
// The smallest phi at which setup_unit_k_excess_lsb <= excess (bisection on the proven bound).
double setup_unit_k_phi_min(const SetupUnitWidths& widths, int cos_width, double psi_max_rad, double excess_lsb);
// |k value - k| for any phi: 8 sin(phi/2) delta + 4 delta^2 with delta = errors.sin_half_phi, at phi_max.
double setup_unit_k_abs_error(const SetupUnitWidths& widths, double psi_max_rad, double phi_max_rad);

// The smallest guard bits g with setup_unit_excess_lsb <= excess_lsb (F = max(W-2, C-1) + g);
// -1 if none up to the model's limits.
int setup_guard_bits(int width, int cos_width, int counter_bits, double psi_max_rad, double excess_lsb);

// psi_max of the widths command's default range (179.9 degrees).
constexpr double default_psi_max_rad = 179.9 * 3.14159265358979323846 / 180;

}  // namespace normgen::ref
