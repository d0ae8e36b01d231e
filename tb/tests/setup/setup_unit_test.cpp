// The set-up unit (ref::SetupUnit) against correctly rounded codes of the exact set-up, on dense
// and adversarial lines: every code within 0.5 + the proven excess, the measured worst printed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <random>
#include <vector>

#include "tests/setup/exact_setup.hpp"
#include <normgen/ref/device_config.hpp>
#include <normgen/ref/line_setup.hpp>
#include <normgen/ref/setup_unit_bound.hpp>

using namespace normgen;
using namespace normgen::ref;
using normgen::test::ExactSetup;
using normgen::test::lsb_error;

namespace {
constexpr double pi = 3.14159265358979323846;

struct Config {
    int width, cos_width, counter_bits;
};

struct Worst {
    double excess = 0;  // measured: code error - 0.5, LSB
    double value = 0;   // measured: |unit value before rounding - exact|, LSB (what the proven excess bounds)
    double k_excess = 0;
    long long codes = 0;
    long long differ_from_double = 0;  // codes unlike the double set-up's (ref::setup_line), each by 1
};

Vec3 unit(Vec3 v) { return (1.0 / norm(v)) * v; }

// Rotates a about the axis by psi: nb at exactly psi from na in the plane orthogonal to axis.
Vec3 rotated(Vec3 a, Vec3 axis, double psi) {
    const Vec3 k = unit(axis);
    return std::cos(psi) * a + std::sin(psi) * cross(k, a) + (1 - std::cos(psi)) * dot(k, a) * k;
}

void check_line(Vec3 na, Vec3 nb, long long n, const Config& c, const SetupUnitWidths& w, double bound, double k_bound,
                double k_phi_min, Worst& worst) {
    na = unit(na), nb = unit(nb);
    const SetupUnit unit_(na, nb, n, w);
    const ExactSetup exact(na, nb, n);
    const int frac = c.width - 2, cos_frac = c.cos_width - 1;
    const code_t lo = -(code_t{1} << (c.width - 1)), hi = (code_t{1} << (c.width - 1)) - 1;
    std::vector<long long> ts{0, 1, n / 2, n - 2, n - 1};
    for (long long t : ts) {
        const auto codes = unit_.normal(t, frac, lo, hi);
        for (int i = 0; i < 3; ++i) {
            const double e = lsb_error(codes[i], exact.normal(t, i), frac) - 0.5;
            worst.excess = std::max(worst.excess, e);
            if (t > 0) {
                const __float128 v = ldexpq(static_cast<__float128>(unit_.normal_value(t, i)), -w.frac_bits);
                worst.value =
                    std::max(worst.value, static_cast<double>(fabsq(v - exact.normal(t, i)) * ldexpq(1, frac)));
            }
            ASSERT_LE(e, bound) << "N(" << t << ")_" << i << " n=" << n << " psi=" << static_cast<double>(exact.psi);
            ++worst.codes;
        }
    }
    // Against today's double set-up: the same code, or (near a tie) one step away.
    DeviceConfig config = DeviceConfig::preset("corrected");
    config.arith.width = c.width;
    config.arith.cos_width = c.cos_width;
    config.counter_width = c.counter_bits;
    const LineSetup exact_codes = setup_line(na, nb, n, config);
    const auto n1 = unit_.normal(1, frac, lo, hi);
    for (int i = 0; i < 3; ++i) {
        ASSERT_LE(std::llabs(n1[i] - exact_codes.n1[i]), 1);
        worst.differ_from_double += n1[i] != exact_codes.n1[i];
    }
    const code_t cos_code = unit_.cos_code(cos_frac, (code_t{1} << c.cos_width) - 1);
    ASSERT_LE(std::llabs(cos_code - exact_codes.cos_code), 1);
    worst.differ_from_double += cos_code != exact_codes.cos_code;
    const double e = lsb_error(cos_code, exact.cos_phi(), cos_frac) - 0.5;
    worst.excess = std::max(worst.excess, e);
    const __float128 cv = ldexpq(static_cast<__float128>(unit_.cos_phi_value()), -w.frac_bits);
    worst.value = std::max(worst.value, static_cast<double>(fabsq(cv - exact.cos_phi()) * ldexpq(1, cos_frac)));
    ASSERT_LE(e, bound) << "cos phi n=" << n << " psi=" << static_cast<double>(exact.psi);
    ++worst.codes;
    if (static_cast<double>(exact.phi) >= k_phi_min) {
        const UnitCoefficient k = unit_.coefficient_k(c.cos_width, 120);
        int exponent = 0;
        frexpq(exact.k(), &exponent);
        const int exact_frac = c.cos_width - exponent;  // the reference register's LSB
        const __float128 value = ldexpq(static_cast<__float128>(k.mantissa), -k.frac_bits);
        const double ek = static_cast<double>(fabsq(value - exact.k()) * ldexpq(1, exact_frac)) - 0.5;
        worst.k_excess = std::max(worst.k_excess, ek);
        ASSERT_LE(ek, k_bound) << "k n=" << n << " phi=" << static_cast<double>(exact.phi);
    }
}

std::vector<Config> configs() { return {{16, 16, 16}, {20, 24, 16}, {28, 28, 16}, {32, 34, 16}}; }

void run_lines(const Config& c, long long random_lines, unsigned seed) {
    const double psi_max = default_psi_max_rad;
    const int g = setup_guard_bits(c.width, c.cos_width, c.counter_bits, psi_max, 1.0 / 32);
    ASSERT_GE(g, 0);
    const SetupUnitWidths w = setup_unit_widths(std::max(c.width - 2, c.cos_width - 1), g, c.counter_bits);
    const double bound = setup_unit_excess_lsb(w, c.width, c.cos_width, psi_max);
    const double k_bound = 1.0 / 32;
    const double k_phi_min = setup_unit_k_phi_min(w, c.cos_width, psi_max, k_bound);
    ASSERT_LE(bound, 1.0 / 32);
    Worst worst;
    const long long max_n = (1LL << c.counter_bits);
    const std::vector<long long> lengths{3, 4, 5, 17, 256, 1000, max_n - 1, max_n};
    const std::vector<Vec3> axes{{0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 1, 1}, {-1, 2, 0.5}};
    const std::vector<Vec3> starts{{1, 0, 0}, {0, 0, 1}, {0, 1, 0}, {1, -1, 0}, {0.6, 0.8, 0}, {0.3, -0.2, 0.9}};
    const double psis[] = {0, 1e-12, 1e-9, 1e-6, 1e-3, 0.1, 0.5, 1.0, pi / 2, 2.0, 3.0, psi_max - 1e-9, psi_max};
    for (const Vec3& axis : axes)
        for (const Vec3& start : starts) {
            const Vec3 a = unit(start - (dot(start, unit(axis))) * unit(axis));
            if (!(norm(start - (dot(start, unit(axis))) * unit(axis)) > 1e-6)) continue;
            for (double psi : psis)
                for (long long n : lengths) {
                    check_line(a, rotated(a, axis, psi), n, c, w, bound, k_bound, k_phi_min, worst);
                    if (::testing::Test::HasFatalFailure()) return;
                }
        }
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> gauss;
    std::uniform_real_distribution<double> unit_interval(0, 1);
    for (long long line = 0; line < random_lines; ++line) {
        const Vec3 a{gauss(rng), gauss(rng), gauss(rng)}, axis{gauss(rng), gauss(rng), gauss(rng)};
        // psi log-uniform over 1e-9 .. psi_max half the time, uniform otherwise.
        const double psi =
            line % 2 ? psi_max * unit_interval(rng) : 1e-9 * std::pow(psi_max / 1e-9, unit_interval(rng));
        const long long n = line % 3 ? 3 + static_cast<long long>(unit_interval(rng) * 2000)
                                     : 3 + static_cast<long long>(unit_interval(rng) * (max_n - 3));
        const Vec3 ap = unit(a - dot(a, unit(axis)) * unit(axis));
        check_line(ap, rotated(ap, axis, psi), n, c, w, bound, k_bound, k_phi_min, worst);
        if (::testing::Test::HasFatalFailure()) return;
    }
    std::printf(
        "W=%d C=%d g=%d F=%d N=%d: %lld codes; unit value error worst %.4g LSB, proven excess %.4g "
        "(measured/bound %.3f); codes: worst error %.4g LSB, %lld N(1)/cos codes unlike the double set-up's; "
        "k (phi >= %.3g): worst %.4g LSB\n",
        c.width, c.cos_width, g, w.frac_bits, w.iterations, worst.codes, worst.value, bound, worst.value / bound,
        0.5 + worst.excess, worst.differ_from_double, k_phi_min, 0.5 + worst.k_excess);
    EXPECT_GT(worst.codes, 1000);
    EXPECT_LE(worst.value, bound);  // the unit's value, before any rounding, inside the proven excess
    EXPECT_GT(worst.value, 0);      // and measured, not vacuous
}
}  // namespace

TEST(SetupUnit, DenseAndAdversarialLinesWithinTheProvenExcess) {
    for (const Config& c : configs()) {
        run_lines(c, 3000, 1234 + c.width);
        if (::testing::Test::HasFatalFailure()) return;
    }
}

TEST(SetupUnitRegression, HundredThousandRandomLines) { run_lines({20, 24, 16}, 100000, 99); }

// Guard bits are the smallest that meet the request: one fewer does not.
TEST(SetupUnit, GuardBitsAreTheSmallestMeetingTheExcess) {
    for (const Config& c : configs())
        for (double excess : {1.0 / 32, 0.25, 0.5}) {
            const int g = setup_guard_bits(c.width, c.cos_width, c.counter_bits, default_psi_max_rad, excess);
            ASSERT_GT(g, 0);
            const int frac = std::max(c.width - 2, c.cos_width - 1);
            EXPECT_LE(setup_unit_excess_lsb(setup_unit_widths(frac, g, 16), c.width, c.cos_width, default_psi_max_rad),
                      excess);
            EXPECT_GT(
                setup_unit_excess_lsb(setup_unit_widths(frac, g - 1, 16), c.width, c.cos_width, default_psi_max_rad),
                excess);
        }
}

// With coarse guard bits the unit's codes do leave the correctly rounded ones (the test above
// could not pass by a unit that ignores its width).
TEST(SetupUnit, FewGuardBitsMissCorrectRounding) {
    const SetupUnitWidths w = setup_unit_widths(14, 0, 16);
    const Vec3 a{1, 0, 0};
    int differ = 0;
    for (int j = 1; j < 400; ++j) {
        const Vec3 b = rotated(a, {0.3, 0.4, 1}, 0.007 * j);
        const SetupUnit u(a, unit(b), 37, w);
        const ExactSetup exact(a, unit(b), 37);
        const auto codes = u.normal(1, 14, -(1 << 15), (1 << 15) - 1);
        for (int i = 0; i < 3; ++i) differ += lsb_error(codes[i], exact.normal(1, i), 14) > 0.5;
    }
    EXPECT_GT(differ, 0);
}
