#pragma once
// Worst-case error bounds of the recurrence forms (docs/error-bound.md).
//
// A form computing x(t+1) = 2 c_q x(t) - x(t-1) + g(t) in fixed point, where the ideal slerp obeys
// the same recurrence with the exact c = cos(phi), has the error
//     e(t) = U_{t-1}(c_q) e(1) - U_{t-2}(c_q) e(0) + sum_k U_{t-1-k}(c_q) (g(k) - 2 (c - c_q) ideal(k)),
// U_j the Chebyshev polynomials of the second kind. The bound takes |U_j(cos theta)| <=
// min(j + 1, max|sin((j+1) theta)| / min sin theta) over an interval of theta that encloses
// acos(c_q) for every line in a sub-interval of psi: rigorous, not sampled.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <normgen/explore/line_metrics.hpp>

namespace normgen::explore {

// Lines whose angle psi between N_A and N_B lies in [lo_deg, hi_deg].
struct PsiRange {
    double lo_deg = 0;
    double hi_deg = 179.9;
};

// The lines a bound covers: a device sized for `pixels` draws every span of min_pixels ..
// pixels pixels whose angle lies in `psi`, and its external unit delivers every loaded code
// (N(0), N(1), the coefficient, reloads) within setup_error_lsb LSB of its register of the exact
// value (0.5: correctly rounded).
struct BoundDomain {
    long long min_pixels = 3;
    long long pixels = 0;
    PsiRange psi;
    double setup_error_lsb = 0.5;
    // Reinsch's k from a fixed-point unit is relative (setup_error_lsb) only for phi >= k_phi_min_rad;
    // below, within k_abs_error of 4 sin^2(phi/2) before its register's rounding (docs/setup-unit.md).
    double k_phi_min_rad = 0;
    double k_abs_error = 0;
};

// The domain of lines of exactly `pixels` pixels with correctly rounded set-up.
inline BoundDomain exact_length(long long pixels, PsiRange psi) { return {pixels, pixels, psi, 0.5, 0, 0}; }

// sup over t < n and over the lines of a range of |N(t) - ideal(t)|, in normal units, and its
// terms. `normal` is infinite where the analysis does not hold (a register could wrap).
struct ErrorBound {
    double normal = 0;
    double setup = 0;        // the set-up rounding of N(0), N(1), carried along
    double rounding = 0;     // the product cuts (and the carry-in's bias)
    double coefficient = 0;  // the quantisation of cos phi (or k)
    // Where the bound is reached: the phi interval (radians) and the longest span there.
    double phi_lo = 0, phi_hi = 0;
    long long span = 0;
    double shade8() const { return ref::shade8_levels * normal; }
    double degrees() const;  // the angle to the ideal: asin(normal), or 180 when normal >= 1
};

// What a three-term recurrence tells the bound about itself on one interval of phi. Errors are
// vector norms in normal units.
struct RecurrenceErrorModel {
    double setup_error = 0;        // |e(0)|, |e(1)|
    double step_error = 0;         // |a(k)|: the rounding one step injects, g(k) = a(k) + b(k+1) - b(k)
    double differenced_error = 0;  // |b(k)|, b(1) = 0: a rounding whose residual the next step takes back
    double coefficient_error = 0;  // |c - c_q|
    double theta_lo = 0, theta_hi = 0;  // encloses acos(c_q), radians, within [0, pi]
};

// Bounds u_j >= |U_j(cos theta)| over [theta_lo, theta_hi] for j = 0 .. pixels-2:
// max_pair = max over t < pixels of u_{t-1} + u_{t-2} (at least 1: t = 0, 1 carry e(0), e(1)),
// sum = the sum of u_j over j <= pixels-3, difference_sum = 1 + the sum over 1 <= j <= pixels-3 of
// bounds of |U_j - U_{j-1}| = |cos((j + 1/2) theta)| / cos(theta/2).
struct ChebyshevSums {
    double max_pair = 1;
    double sum = 0;
    double difference_sum = 1;
};
ChebyshevSums chebyshev_u_sums(long long pixels, double theta_lo, double theta_hi);

// A sub-interval of phi (radians) and the most pixels a line of the domain has there: a line of
// m pixels has phi = psi / (m - 1) and pixels t < m, so t phi <= psi_max bounds t.
struct PhiInterval {
    double lo = 0, hi = 0;
    long long span = 0;  // the longest line with phi in [lo, hi]: min(n, 1 + psi_max / lo)
};

// Intervals that cover phi = psi / (m - 1) for every m and psi of the domain, widened by the
// double rounding of the set-up: [psi_min / (n - 1), psi_max / (min_pixels - 1)], cut at a fixed
// geometric grid (ratio 1.02 from 1e-8 degrees).
std::vector<PhiInterval> phi_intervals(const BoundDomain& domain);

// The coefficient model and Chebyshev sums of every interval of a domain, for lines run at most
// `segment` pixels from their loads: they depend on the coefficient's register (C, the set-up
// error), not on W, rounding or carry-in, so the width chooser's candidates share them.
struct IntervalTerms {
    PhiInterval interval;
    RecurrenceErrorModel coefficient;  // coefficient_error and the theta interval
    ChebyshevSums sums;
};
using CoefficientModel = std::function<RecurrenceErrorModel(const PhiInterval&)>;
// Memoised under `key`, which must name everything `model` depends on besides the domain. With
// `stride` K, the sums are those of the longest of K interleaved sub-sequences of each line
// (pixels t = r, r + K, ...: ceil(min(span, segment) / K) of them), the look-ahead forms'.
std::shared_ptr<const std::vector<IntervalTerms>> interval_terms(const std::string& key, const BoundDomain& domain,
                                                                 long long segment, const CoefficientModel& model,
                                                                 long long stride = 1);

// The largest bound over the intervals for the per-step errors of one configuration (the terms'
// coefficient parts filled in), with where it is reached.
ErrorBound bound_over_terms(const std::vector<IntervalTerms>& terms, double setup_error, double step_error,
                            double differenced_error = 0);

// Margins for the double-precision evaluation of the bound (libm within a few ulp).
double round_up(double x);
double round_down(double x);

}  // namespace normgen::explore
