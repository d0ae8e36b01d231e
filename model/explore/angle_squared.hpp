#pragma once
// The squared angle theta^2 between a decoded normal and the ideal, theta = atan2(|g x i|, g.i)
// in [0, pi], without a libm call: a series below 5.7 degrees, an own atan2 above, both
// branch-free so that the lane engine vectorises them and LineMetrics::add, its scalar twin,
// gives the same bits (docs/exploration.md, "Metrics"). Compile every user without FP
// contraction (a fused multiply-add would round differently from one lane to the other).
#include <cmath>

namespace normgen::explore {

namespace atan_kernel {
// Cephes' atan (S. L. Moshier): atan(u) = u + u^3 P(u^2) / Q(u^2) for |u| <= 0.66, peak
// relative error 2.6e-18 in exact arithmetic. Q is monic.
constexpr double p4 = -8.750608600031904122785e-1, p3 = -1.615753718733365076637e1, p2 = -7.500855792314704667340e1,
                 p1 = -1.228866684490136173410e2, p0 = -6.485021904942025371773e1;
constexpr double q4 = 2.485846490142306297962e1, q3 = 1.650270098316988542046e2, q2 = 4.328810604912902668951e2,
                 q1 = 4.853903996359136964868e2, q0 = 1.945506571482613964425e2;
// pi/4 in two parts: k * pio4_hi is exact for k = 0..4 (pio4_hi has 50 significant bits).
constexpr double pio4_hi = 0x1.921fb54442d18p-1, pio4_lo = 3.061616997868382943065e-17;
constexpr double split = 0.66;  // above, u = (r - 1) / (r + 1) and pi/4 added; r - 1 is exact there
constexpr double pi2 = 3.14159265358979323846 * 3.14159265358979323846;
}  // namespace atan_kernel

// theta^2 for the angle between g and i from cross2 = |g x i|^2 and dot = g.i; pi^2 (180
// degrees, as ref::measure_error) for a zero normal, g2 = |g|^2 <= 0. With y = sqrt(cross2),
// r = min(y, |dot|) / max(y, |dot|) in [0, 1], and theta = k pi/4 + s atan(u) for a k in 0..4,
// a sign s and u = r or (r - 1) / (r + 1) in [-0.21, 0.66]. Every choice is a select on
// values computed in both arms. Relative error of theta^2 against atan2l: at most 3.5
// DBL_EPSILON, found by a search (AngleSquared.*, tb/tests/explore/angle_squared_test.cpp), not proven.
inline double angle_squared_atan(double cross2, double dot, double g2) {
    using namespace atan_kernel;
    const double y = std::sqrt(cross2), x = std::fabs(dot);
    const bool swap = y > x;  // beyond 45 degrees from the dot's axis: atan(r) = pi/2 - atan(1/r)
    const double hi = swap ? y : x, lo = swap ? x : y;
    const bool big = lo > split * hi;
    const double num = big ? lo - hi : lo, den = big ? lo + hi : hi;
    const double u = num / (den > 0 ? den : 1.0);  // den = 0 only for a zero normal
    const double z = u * u;
    const double p = (((p4 * z + p3) * z + p2) * z + p1) * z + p0;
    const double q = ((((z + q4) * z + q3) * z + q2) * z + q1) * z + q0;
    const double a = u + u * (z * (p / q));
    const double k1 = big ? 1.0 : 0.0;
    const double k2 = swap ? 2.0 - k1 : k1, s2 = swap ? -1.0 : 1.0;
    const bool back = dot < 0;
    const double k = back ? 4.0 - k2 : k2, s = back ? -s2 : s2;
    const double theta = k * pio4_hi + (s * a + k * pio4_lo);
    return g2 > 0 ? theta * theta : pi2;
}

// Small angles by the series asin(s)^2 = sum a_k s^(2k) in x = s^2 = sin^2 = cross2 / (g2 i2),
// a_1 = 1, a_(k+1) = a_k 2k^2 / ((2k+1)(k+1)): 4 terms below x = 1e-4 (0.57 degrees) and 9
// terms below 0.01 (5.7 degrees), where the first omitted term is under 1e-17 relative. Its
// chain is shorter than the atan2's: it is the latency of the one-point-at-a-time inner loop.
namespace asin2 {
constexpr double a2 = 1.0 / 3, a3 = a2 * 8 / 15, a4 = a3 * 18 / 28, a5 = a4 * 32 / 45, a6 = a5 * 50 / 66,
                 a7 = a6 * 72 / 91, a8 = a7 * 98 / 120, a9 = a8 * 128 / 153;
constexpr double short_below = 1e-4, long_below = 0.01;  // x = sin^2 where 4 and 9 terms suffice
inline double short_series(double x) { return x * ((1 + a2 * x) + x * x * (a3 + a4 * x)); }
inline double long_series(double x) {
    const double x2 = x * x, x4 = x2 * x2;
    return x * ((1 + a2 * x) + x2 * (a3 + a4 * x) + x4 * ((a5 + a6 * x) + x2 * (a7 + a8 * x)) + x4 * x4 * a9);
}
// The series applies: a non-zero normal less than 5.7 degrees off (x = sin^2 < 0.01, dot > 0).
inline bool applies(double x, double dot, double g2) { return g2 > 0 && dot > 0 && x < long_below; }
inline double series(double x) { return x < short_below ? short_series(x) : long_series(x); }
}  // namespace asin2

// theta^2 (rad^2) from |g x i|^2, g.i, |g|^2 and |i|^2, one pixel at a time. The atan2 side
// is a call (line_metrics.cpp), so that LineMetrics::add stays small enough to inline into the
// forms' loops; the lane engine computes both sides and selects.
double angle_squared_general(double cross2, double dot, double g2);
inline double angle_squared(double cross2, double dot, double g2, double i2) {
    const double x = cross2 / (g2 * i2);
    return asin2::applies(x, dot, g2) ? asin2::series(x) : angle_squared_general(cross2, dot, g2);
}

}  // namespace normgen::explore
