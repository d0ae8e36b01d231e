// angle_squared against atan2l in long double on an adversarial set of (cross2, dot): the
// bound it asserts is what docs/exploration.md ("Metrics") states, found by this search, not proven.
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstdio>
#include <random>
#include <tuple>

#include <normgen/explore/angle_squared.hpp>

using namespace normgen::explore;

namespace {
// Relative error bound of theta^2, in DBL_EPSILON = 2^-52. For small angles theta = atan(u),
// u = sqrt(cross2) / |dot|: the sqrt, the division and u + u z P/Q round once each (2^-53
// relative), theta's error counts twice in theta^2 and the square rounds once: 7 * 2^-53 to
// first order. Larger angles round more often but are less sensitive; the search finds 3.04.
constexpr double bound_eps = 3.5;

long double reference(double cross2, double dot) {
    const long double theta = atan2l(sqrtl(static_cast<long double>(cross2)), static_cast<long double>(dot));
    return theta * theta;
}

// The largest relative error seen, in DBL_EPSILON, over the calls of `check`.
struct Worst {
    double eps = 0, cross2 = 0, dot = 0;
    long long count = 0;
    void check(double cross2_in, double dot_in) {
        const long double want = reference(cross2_in, dot_in);
        const double got = angle_squared_atan(cross2_in, dot_in, 1.0);
        const double e = want == 0
                             ? (got == 0 ? 0 : INFINITY)
                             : static_cast<double>(fabsl(static_cast<long double>(got) - want) / want) / DBL_EPSILON;
        ++count;
        if (e > eps) std::tie(eps, cross2, dot) = std::tie(e, cross2_in, dot_in);
    }
    // An angle theta at magnitude m: (m sin theta)^2 and m cos theta, as doubles.
    void check_angle(double theta, double m) {
        const double y = m * std::sin(theta);
        check(y * y, m * std::cos(theta));
    }
};

void expect_within_bound(const Worst& w) {
    EXPECT_LE(w.eps, bound_eps) << "worst at cross2 = " << std::hexfloat << w.cross2 << ", dot = " << w.dot;
    std::printf("%lld pairs, worst relative error %.3f DBL_EPSILON (bound %.1f)\n", w.count, w.eps, bound_eps);
}

// Magnitudes |g||i| from 2^-60 to 2^60 (the sweep's are 2^-46 to 2).
const double magnitudes[] = {0x1p-60, 0x1.8p-46, 0x1p-20, 0.3, 1.0, 1.7, 0x1.fffffffffffffp0, 0x1p30, 0x1p60};
}  // namespace

TEST(AngleSquared, ExactCases) {
    EXPECT_EQ(angle_squared_atan(0, 0, 0), M_PI * M_PI);    // a zero normal: 180 degrees
    EXPECT_EQ(angle_squared_atan(0, 1.0, 1.0), 0.0);        // along the ideal
    EXPECT_EQ(angle_squared_atan(0, 0x1p-40, 1.0), 0.0);
    const double quarter = 0x1.921fb54442d18p0 * 0x1.921fb54442d18p0;  // (pi/2)^2 as the product of doubles
    EXPECT_NEAR(angle_squared_atan(1.0, 0.0, 1.0), quarter, 2 * DBL_EPSILON * quarter);
    EXPECT_NEAR(angle_squared_atan(1.0, -0.0, 1.0), quarter, 2 * DBL_EPSILON * quarter);
    EXPECT_NEAR(angle_squared_atan(0, -1.0, 1.0), M_PI * M_PI, 2 * DBL_EPSILON * M_PI * M_PI);  // backwards
}

TEST(AngleSquared, NearZeroNinetyAndOneEightyDegrees) {
    Worst w;
    for (const double m : magnitudes)
        for (int e = 0; e <= 140; ++e)  // angles 2^-140 .. 1 rad away from 0, 90 and 180 degrees
            for (const double f : {1.0, 1.1, 1.4142135623730951, 1.9999999999999998}) {
                const double d = std::ldexp(f, -e);
                w.check_angle(d, m);
                w.check_angle(M_PI_2 - d, m);
                w.check_angle(M_PI_2 + d, m);
                w.check_angle(M_PI - d, m);
                // tiny cross2 or tiny dot given directly, both signs of dot
                const double small = m * d;
                w.check(small * small, m);
                w.check(small * small, -m);
                w.check(m * m, small);
                w.check(m * m, -small);
            }
    for (const double m : magnitudes) {
        w.check(m * m, 0.0);
        w.check(m * m, -0.0);
    }
    expect_within_bound(w);
    EXPECT_GT(w.count, 40000);
}

TEST(AngleSquared, AtTheReductionBoundaries) {
    // min / max = 1 (45 and 135 degrees: where cross2 and dot trade places) and 0.66 (the switch to
    // (r - 1) / (r + 1)), each side a few ulp, the larger of the two either cross or dot, dot of either sign.
    Worst w;
    for (const double m : magnitudes)
        for (const double r : {1.0, 0.66})
            for (int k = -64; k <= 64; ++k) {
                double lo = m * r;
                for (int j = 0; j < std::abs(k); ++j) lo = std::nextafter(lo, k < 0 ? 0.0 : 2 * m);
                for (const double sign : {1.0, -1.0}) {
                    w.check(lo * lo, sign * m);  // cross the smaller
                    w.check(m * m, sign * lo);   // dot the smaller
                }
            }
    expect_within_bound(w);
}

TEST(AngleSquared, RandomAnglesAndMagnitudes) {
    std::mt19937_64 rng(14);
    std::uniform_real_distribution<double> unit(0, 1);
    Worst w;
    for (int k = 0; k < 1000000; ++k) {
        const double theta = k % 2 ? M_PI * unit(rng) : std::ldexp(unit(rng), -static_cast<int>(rng() % 60));
        const double m = std::ldexp(0.5 + unit(rng), static_cast<int>(rng() % 81) - 40);
        w.check_angle(theta, m);
    }
    // and (cross2, dot) independent: any pair the metric may see
    for (int k = 0; k < 1000000; ++k) {
        const double c = std::ldexp(unit(rng), -static_cast<int>(rng() % 80));
        w.check(c, std::ldexp(2 * unit(rng) - 1, -static_cast<int>(rng() % 40)));
    }
    expect_within_bound(w);
}
