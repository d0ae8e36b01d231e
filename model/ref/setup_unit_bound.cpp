#include <normgen/ref/setup_unit_bound.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace normgen::ref {

namespace {
constexpr double half_pi = 1.57079632679489661923;
// Margin on every constant computed in double, so the bound stays an upper bound.
double up(double x) { return x * (1 + 1e-12) + 1e-300; }

struct Core {
    double u = 0;       // 2^-F
    int n_iter = 0;
    double gain = 0;    // K_N
    double rounding = 0;  // |v~_N - v_N| <= rounding: sum_i prod_{j>i} k_j sqrt(2) u
    double rotation_angle = 0;  // |theta - sum sigma_i atan 2^-i| in rotation mode
    double table = 0;   // sum_i |alpha^_i - alpha_i|
    // |y~_N| in vectoring: x 2^-(N-1) + (N-1) u, x <= x_max
    double residual(double x_max) const { return up(x_max * std::ldexp(1.0, 1 - n_iter) + (n_iter - 1) * u); }
    // |x~_N - K|v|| of one vectoring pass with |v| <= v_max
    double norm_error(double v_max) const { return up(rounding + residual(gain * v_max + rounding)); }
};

Core core(const SetupUnitWidths& w) {
    Core c;
    c.u = std::ldexp(1.0, -w.frac_bits);
    c.n_iter = w.iterations;
    std::vector<double> k(w.iterations);
    double gain = 1;
    for (int i = 0; i < w.iterations; ++i) gain *= k[i] = std::sqrt(1 + std::ldexp(1.0, -2 * i));
    c.gain = up(gain);
    double sum = 0, tail = 1;
    for (int i = w.iterations - 1; i >= 0; --i) {
        sum += tail;
        tail *= k[i];
    }
    c.rounding = up(sum * std::sqrt(2.0) * c.u);
    c.table = up((0.5 + 1e-9) * w.iterations * c.u);  // each entry rounded to nearest from 113 bits
    const double last_entry = std::atan(std::ldexp(1.0, 1 - w.iterations)) + 0.5 * c.u;
    c.rotation_angle = up(last_entry + c.table);
    return c;
}

// |q - K|v_q|| of norm3 (vectoring, times 1/K, vectoring) on a 3-vector with |v_q| <= v_max.
double norm3_error(const Core& c, double v_max) {
    const double e1 = c.norm_error(v_max);
    const double inv = 1 / c.gain + c.u / 2;
    const double rho = up(e1 * inv + v_max * c.gain * c.u / 2 + c.u);
    return up(c.gain * rho + c.norm_error(v_max + rho));
}
}  // namespace

SetupUnitErrors setup_unit_errors(const SetupUnitWidths& w, double psi_max_rad) {
    const Core c = core(w);
    const double u = c.u, K = c.gain, root3 = std::sqrt(3.0);
    // Each input vector within `in` of its unit direction: rounding to F bits (sqrt3 u / 2) and
    // the double normalisation of ref::setup_line (its length within 3 ulps, each component
    // rounded once more: below 4 2^-53 = 2^-51).
    const double in = up(root3 * u / 2 + 0x1p-51);
    const double s_exact_min = 2 * std::cos(psi_max_rad / 2);
    const double s_min = s_exact_min - 2 * in;
    const double e_s = norm3_error(c, 2 + 2 * in);
    const double e_d = norm3_error(c, root3);  // D' has components below 1
    SetupUnitErrors e;
    // Angle pass on (q_S, q_D >> e), target (K|S_q|, K|D_q|) of length >= 2K (1 - in).
    const double target_min = 2 * K * (1 - in);
    const double input_error = std::hypot(e_s, e_d + u);
    const double length_min = target_min - input_error;
    const double x_max = K * (2 * K * (1 + in) + input_error) + c.rounding;
    const double y_residual = c.residual(x_max);
    const double x_final_min = K * length_min - c.rounding - y_residual;
    e.half_psi = up(half_pi * input_error / target_min       // the pass's input errors
                    + half_pi * std::sqrt(2.0) * in          // the inputs: (|S|, |D|) moves by sqrt2 2 in
                    + c.table + y_residual / x_final_min     // the pass itself
                    + half_pi * c.rounding / (K * length_min));
    const double theta = up(e.half_psi + 1.5 * u);  // t phi - psi/2, n >= 3
    e.phi = theta;                                  // phi rounded to F bits: 2/(n-1) <= 1
    const double half_phi = up(e.half_psi / 2 + u);
    const double unit_vector = up(c.rounding + (1 + K * u / 2) * c.rotation_angle + K * u / 2);
    e.cos_phi = up(unit_vector + e.phi);
    e.sin_half_phi = up(unit_vector + half_phi);
    // N(t)_i: rotation of (S_i / K|S|, -D'_i / K|D'|) by theta.
    const double ex = up(u + e_s / (K * s_min - e_s) + 4 * in / (K * s_exact_min));
    const double ey = up(u + e_d / (K / 2 - e_d));
    const double v0 = 1 / K + ex + ey;
    e.normal = up(c.rounding + K * v0 * c.rotation_angle + K * ex + K * ey + 2 * in + 3 * theta);
    return e;
}

double setup_unit_excess_lsb(const SetupUnitWidths& w, int width, int cos_width, double psi_max_rad) {
    const SetupUnitErrors e = setup_unit_errors(w, psi_max_rad);
    const double normal_lsb = std::ldexp(1.0, -(width - 2)), cos_lsb = std::ldexp(1.0, -(cos_width - 1));
    const double input = up(std::ldexp(1.0, -w.frac_bits) / 2 + 0x1p-51);  // N(0): the quantised input
    return up(std::max({e.normal / normal_lsb, input / normal_lsb, e.cos_phi / cos_lsb}));
}

double setup_unit_k_excess_lsb(const SetupUnitWidths& w, int cos_width, double psi_max_rad, double phi_min_rad) {
    const double delta = setup_unit_errors(w, psi_max_rad).sin_half_phi;
    const double s = std::sin(phi_min_rad / 2);
    if (!(s > delta)) return std::numeric_limits<double>::infinity();
    // ulp(k) > k 2^-C and a change of binade at most doubles the error (docs/setup-unit.md).
    const double relative = 2 * delta / s + (delta / s) * (delta / s);
    return up(std::ldexp(relative, cos_width + 1));
}

double setup_unit_k_phi_min(const SetupUnitWidths& w, int cos_width, double psi_max_rad, double excess_lsb) {
    double lo = 0, hi = half_pi;
    if (setup_unit_k_excess_lsb(w, cos_width, psi_max_rad, hi) > excess_lsb)
        return std::numeric_limits<double>::infinity();
    for (int i = 0; i < 200; ++i) {
        const double mid = std::sqrt(lo * hi) > 0 ? std::sqrt(lo * hi) : hi / 1e30;
        (setup_unit_k_excess_lsb(w, cos_width, psi_max_rad, mid) <= excess_lsb ? hi : lo) = mid;
    }
    return hi;
}

double setup_unit_k_abs_error(const SetupUnitWidths& w, double psi_max_rad, double phi_max_rad) {
    const double delta = setup_unit_errors(w, psi_max_rad).sin_half_phi;
    return up(8 * std::sin(std::min(phi_max_rad, 2 * half_pi) / 2) * delta + 4 * delta * delta);
}

int setup_guard_bits(int width, int cos_width, int counter_bits, double psi_max_rad, double excess_lsb) {
    const int register_frac = std::max(width - 2, cos_width - 1);
    for (int g = 0; register_frac + g <= 120; ++g) {
        const SetupUnitWidths w = setup_unit_widths(register_frac, g, counter_bits);
        if (setup_unit_excess_lsb(w, width, cos_width, psi_max_rad) <= excess_lsb) return g;
    }
    return -1;
}

}  // namespace normgen::ref
