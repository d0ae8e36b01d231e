// The fixed-point recurrence against the exact recurrence on the same quantised inputs.
// Derived bound (docs/number-formats.md): with carry-in 1 each step adds one rounding error
// |d| <= 1/2 LSB (nearest) or < 1 LSB (truncate), and the recurrence propagates an error
// injected at step k to step t through U_{t-k-1}(c), the Chebyshev polynomial of the second
// kind, so |e(t)| <= d_max * sum_{j=0}^{t-2} |U_j(c_q)|.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include <normgen/ref/reference_line.hpp>

using namespace normgen;
using namespace normgen::ref;

namespace {
struct LineErrorStats {
    double worst_ratio = 0;  // max over t of |e(t)| / bound(t)
    double worst_lsb = 0;
    double mean_signed_lsb = 0;
};

LineErrorStats measure(Vec3 na, Vec3 nb, long long n, const DeviceConfig& cfg, double d_max) {
    const LineSetup s = setup_line(na, nb, n, cfg);
    const auto normals = reference_line(s, cfg.arith, n - 2);
    const long double c = std::ldexp(static_cast<long double>(s.cos_code), -cfg.arith.cos_frac_bits());
    LineErrorStats run;
    long double sum_signed = 0;
    for (int i = 0; i < 3; ++i) {
        long double prev = s.n0[i], cur = s.n1[i];  // exact recurrence in units of one LSB
        long double u_prev = 0, u_cur = 1, bound_sum = 0;  // U_{-1}, U_0
        for (const auto& normal : normals) {
            bound_sum += std::fabs(u_cur);
            const long double u_next = 2 * c * u_cur - u_prev;
            u_prev = u_cur;
            u_cur = u_next;
            const long double next = 2 * c * cur - prev;
            prev = cur;
            cur = next;
            const long double error = static_cast<long double>(normal.code[i]) - next;
            sum_signed += error;
            run.worst_lsb = std::max(run.worst_lsb, static_cast<double>(std::fabs(error)));
            run.worst_ratio = std::max(run.worst_ratio, static_cast<double>(std::fabs(error) / (d_max * bound_sum)));
        }
    }
    run.mean_signed_lsb = static_cast<double>(sum_signed / (3.0L * normals.size()));
    return run;
}

Vec3 random_unit(std::mt19937_64& rng) {
    std::normal_distribution<double> g;
    return {g(rng), g(rng), g(rng)};
}

DeviceConfig corrected(int w, int c, Rounding r) {
    DeviceConfig cfg = DeviceConfig::preset("corrected");
    cfg.arith.width = w;
    cfg.arith.cos_width = c;
    cfg.arith.rounding = r;
    return cfg;
}
}  // namespace

namespace {
// Random lines at every W (C = W) and pixel count of a case, from one seeded generator, against
// the bound with d_max for its rounding.
struct BoundRun {
    const char* name;
    Rounding rounding;
    double d_max;
    unsigned seed;
    std::vector<int> widths;
    std::vector<long long> pixels;
};

class RecurrenceWithinBound : public ::testing::TestWithParam<BoundRun> {};
void PrintTo(const BoundRun& r, std::ostream* os) { *os << r.name; }
}  // namespace

TEST_P(RecurrenceWithinBound, EveryErrorWithinTheDerivedBound) {
    const BoundRun& b = GetParam();
    std::mt19937_64 rng(b.seed);
    for (int w : b.widths)
        for (long long n : b.pixels)
            for (int k = 0; k < 8; ++k) {
                const LineErrorStats run =
                    measure(random_unit(rng), random_unit(rng), n, corrected(w, w, b.rounding), b.d_max);
                EXPECT_LE(run.worst_ratio, 1.0) << "W=" << w << " n=" << n;
            }
}

INSTANTIATE_TEST_SUITE_P(
    RecurrenceBound, RecurrenceWithinBound,
    ::testing::Values(BoundRun{"NearestCarryInOne", Rounding::nearest, 0.5, 7, {16, 24, 32}, {3, 17, 256, 1024}},
                      BoundRun{"Truncate", Rounding::truncate, 1.0, 8, {24}, {512}}),
    [](const ::testing::TestParamInfo<BoundRun>& info) { return std::string(info.param.name); });

TEST(RecurrenceBound, CarryInZeroBreaksTheBound) {
    // The literal adder subtracts one extra LSB per step: a systematic drift that a nearest-
    // rounding bound cannot cover on a long line.
    std::mt19937_64 rng(9);
    DeviceConfig literal = corrected(24, 24, Rounding::nearest);
    literal.arith.carry_in = 0;
    const LineErrorStats run = measure(random_unit(rng), random_unit(rng), 1024, literal, 0.5);
    EXPECT_GT(run.worst_ratio, 1.5);
    EXPECT_LT(run.mean_signed_lsb, -10.0);
}
