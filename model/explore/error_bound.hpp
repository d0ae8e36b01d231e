#pragma once
// Worst-case error bounds of the recurrence forms (docs/error-bound.md).
//
// A form computing x(t+1) = 2 c_q x(t) - x(t-1) + g(t) in fixed point, where the ideal slerp obeys
// the same recurrence with the exact c = cos(phi), has the error
//     e(t) = U_{t-1}(c_q) e(1) - U_{t-2}(c_q) e(0) + sum_k U_{t-1-k}(c_q) (g(k) - 2 (c - c_q) ideal(k)),
// U_j the Chebyshev polynomials of the second kind. The bound takes |U_j(cos theta)| <=
// min(j + 1, max|sin((j+1) theta)| / min sin theta) over an interval of theta that encloses
// acos(c_q) for every line in a sub-interval of psi: rigorous, not sampled.
#include <optional>
#include <utility>
#include <vector>

#include "line_metrics.hpp"

namespace normgen::explore {

// Lines whose angle psi between N_A and N_B lies in [lo_deg, hi_deg].
struct PsiRange {
    double lo_deg = 0;
    double hi_deg = 179.9;
};

// sup over t < n and over the lines of a range of |N(t) - ideal(t)|, in normal units, and its
// terms. `normal` is infinite where the analysis does not hold (a register could wrap).
struct ErrorBound {
    double normal = 0;
    double setup = 0;        // the set-up rounding of N(0), N(1), carried along
    double rounding = 0;     // the product cuts (and the carry-in's bias)
    double coefficient = 0;  // the quantisation of cos phi (or k)
    double shade8() const { return shade8_levels * normal; }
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

// sup over t < pixels of |e(t)| for one interval's model (a pure function of its arguments;
// the sums are memoised, as the width chooser asks for the same intervals many times).
ErrorBound recurrence_bound(long long pixels, const RecurrenceErrorModel& model);

// The intervals of phi = psi / (n - 1), radians, that cover `psi` for n pixels, widened by the
// double rounding of the set-up. Geometric sub-intervals (ratio 1.02) above 0.001 degrees.
std::vector<std::pair<double, double>> phi_intervals(long long pixels, PsiRange psi);

// The largest of `bound_of(phi_lo, phi_hi)` over phi_intervals(pixels, psi).
template <typename BoundOf>
ErrorBound max_over_range(long long pixels, PsiRange psi, BoundOf bound_of) {
    ErrorBound worst;
    for (const auto& [lo, hi] : phi_intervals(pixels, psi)) {
        const ErrorBound b = bound_of(lo, hi);
        if (b.normal > worst.normal) worst = b;
    }
    return worst;
}

// Margins for the double-precision evaluation of the bound (libm within a few ulp).
double round_up(double x);
double round_down(double x);

}  // namespace normgen::explore
