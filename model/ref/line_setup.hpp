#pragma once
// The "external unit" the patent assumes: from N_A, N_B and the pixel count n it computes
// what is loaded on pins 16-23 (N(0), N(1), cos phi, the counter value), and the ideal
// slerp (closed form (6)) that the fixed-point result is measured against.
#include <array>

#include <normgen/ref/device_config.hpp>
#include <normgen/ref/vec3.hpp>

namespace normgen::ref {

// Inputs closer than this to antiparallel are rejected: the plane of interpolation (N_K) is
// undefined at psi = pi and ill-conditioned next to it (docs/open-points.md, OP12).
constexpr double antiparallel_limit_rad = 1e-6;
// Below this |N_B - N_A (N_A.N_B)| the inputs are treated as parallel: psi = 0, N(t) = N_A.
constexpr double parallel_limit = 1e-12;

constexpr int setup_exact = -1, setup_auto_guard_bits = -2;

struct LineSetup {
    Vec3 na, nb;                  // unit inputs (normalised copies of what was given)
    Vec3 nk;                      // unit vector orthogonal to na in the plane of na, nb (0 if parallel)
    bool na_was_normalised = false;
    bool nb_was_normalised = false;
    bool parallel = false;        // psi = 0 (within parallel_limit)
    double psi = 0;               // angle between na and nb, radians
    double phi = 0;               // psi / (n - 1)
    long long pixels = 0;         // n
    std::array<code_t, 3> n0{};   // register codes loaded by pins 16/18/20
    std::array<code_t, 3> n1{};   // pins 17/19/21
    code_t cos_code = 0;          // pin 22
    long long counter = 0;        // pin 23 (n-2 or n-3, per the variant)
    // -1: the codes are the double-precision set-up's (--setup exact); else they are the set-up
    // unit's at these guard bits (--setup device, docs/setup-unit.md); setup_auto_guard_bits: at
    // the guard bits that give 1/32 LSB at each configuration's widths.
    int device_guard_bits = -1;
    int device_frac_bits = 0;     // the unit's F when device_guard_bits >= 0

    Vec3 ideal(long long t) const;   // closed form (6): na cos(t phi) + nk sin(t phi)
};

// Throws FieldError (na, nb, pixels) for zero/NaN/infinite vectors, nearly antiparallel inputs, n < 3, or a count
// that does not fit counter 14.
LineSetup setup_line(Vec3 na, Vec3 nb, long long pixels, const DeviceConfig& config);

}  // namespace normgen::ref
