// Each alternative form and prior-art model against a double-precision version of the same
// algorithm at wide widths, with bounds derived from its rounding steps (in the comments).
#include <gtest/gtest.h>

#include <cmath>

#include <normgen/explore/deering_form.hpp>
#include <normgen/explore/form_registry.hpp>
#include <normgen/ref/reference_line.hpp>
#include <normgen/explore/reinsch_form.hpp>
#include <normgen/explore/sweep.hpp>

using namespace normgen;
using namespace normgen::explore;

namespace {
ref::ArithConfig wide(int w, int c, ref::Rounding r = ref::Rounding::nearest) {
    ref::ArithConfig a;
    a.width = w;
    a.cos_width = c;
    a.rounding = r;
    return a;
}

struct FormRun {
    ref::LineSetup setup;
    SweepResult result;
};

FormRun run(const std::string& form_name, const ref::ArithConfig& a, long long pixels, double psi_deg) {
    const auto form = make_form(form_name);
    const LinePoint line{pixels, psi_deg, std::nullopt, psi_line_start(), psi_line_end(psi_deg)};
    FormRun r{line_setup(line), {}};
    const IdealLine ideal(r.setup);
    r.result = run_point({r.setup, ideal}, {form.get(), a}, 0.5, true);
    return r;
}

// Linear interpolation of the unit ends, in double.
ref::Vec3 lerp(const ref::LineSetup& s, long long t) {
    const double u = static_cast<double>(t) / static_cast<double>(s.pixels - 1);
    return s.na + u * (s.nb - s.na);
}

ref::Vec3 unit(ref::Vec3 v) { return (1 / ref::norm(v)) * v; }

double max_component_lsb(const std::array<ref::code_t, 3>& code, ref::Vec3 expected, const ref::ArithConfig& a) {
    return ref::measure_error(code, expected, a).max_lsb;
}
}  // namespace

TEST(Reinsch, WithinTheRoundingBoundOfTheExactDifferenceForm) {
    // Exactly, the difference form is N(t+1) = (2 - k) N(t) - N(t-1): a rounding error r in D at
    // step s reaches N(t) times U_{t-s-1}(1 - k/2), |U_m| <= m + 1. With |r| <= 1/2 LSB (nearest),
    // |e(t)| <= (1/2) sum_{s=2..t} (t - s + 1) = t (t - 1) / 4 LSB.
    for (long long n : {64LL, 256LL, 1000LL})
        for (double psi : {1.0, 45.0, 150.0}) {
            const ref::ArithConfig a = wide(44, 40);
            const FormRun r = run("reinsch", a, n, psi);
            const ref::LineSetup loaded = patent_setup(r.setup, a);
            const double half = std::sin(loaded.phi / 2);
            const ScaledCoefficient k = scale_coefficient(4 * half * half, a.cos_width);
            const long double kv = std::ldexp(static_cast<long double>(k.mantissa), -k.frac_bits);
            double worst_ratio = 0;
            for (int i = 0; i < 3; ++i) {
                long double nv = loaded.n1[i], d = loaded.n1[i] - loaded.n0[i];  // in LSB units
                for (long long t = 2; t < n; ++t) {
                    d -= kv * nv;
                    nv += d;
                    const double e = std::fabs(static_cast<double>(r.result.trace[t].code[i] - nv));
                    const double bound = 0.25 * static_cast<double>(t * (t - 1)) + 1e-6;
                    worst_ratio = std::max(worst_ratio, e / bound);
                }
            }
            EXPECT_LE(worst_ratio, 1.0) << "n=" << n << " psi=" << psi;
            EXPECT_EQ(r.result.summary.overflow_count, 0);
        }
}

TEST(Reinsch, KeepsItsCoefficientWhereCosPhiQuantisesToOne) {
    // C = 16, n = 1024, psi = 45: cos(phi) = 1 - 2.9e-7 rounds to exactly 1 in register 13 and the
    // direct form extrapolates linearly; k = 2 - 2 cos(phi) keeps 16 significant bits.
    const ref::ArithConfig a = wide(32, 16);
    const FormRun patent = run("patent", wide(32, 16), 1024, 45);
    const FormRun reinsch = run("reinsch", a, 1024, 45);
    EXPECT_EQ(patent_setup(patent.setup, a).cos_code, ref::code_t{1} << a.cos_frac_bits());
    EXPECT_GT(patent.result.summary.max_err_shade8_lsb, 10.0);
    EXPECT_LT(reinsch.result.summary.max_err_shade8_lsb, patent.result.summary.max_err_shade8_lsb / 100);
}

TEST(Reinsch, CoefficientHasCSignificantBits) {
    for (double k : {1e-12, 3e-7, 0.01, 1.9}) {
        const ScaledCoefficient s = scale_coefficient(k, 20);
        EXPECT_GE(s.mantissa, 1 << 19);
        EXPECT_LT(s.mantissa, 1 << 20);
        EXPECT_NEAR(std::ldexp(static_cast<double>(s.mantissa), -s.frac_bits), k, k * std::ldexp(1.0, -20));
    }
    EXPECT_EQ(scale_coefficient(0, 20).mantissa, 0);
}

TEST(Lyon, MatchesTheDoubleTaylorNormalisation) {
    // Codes of the interpolation: <= 1/4 LSB accumulated + 1/2 LSB cut = 3/4 LSB per component.
    // N.N: 2 |N|_1 (3/4) + 3 (1/2) <= 4.1 LSB; output N (3 - N.N)/2: 1.5 (3/4) + 4.1/2 + 1/2 < 4 LSB.
    for (double psi : {5.0, 40.0, 90.0}) {
        const ref::ArithConfig a = wide(44, 16);
        const FormRun r = run("lyon", a, 300, psi);
        double worst = 0;
        for (long long t = 0; t < 300; ++t) {
            const ref::Vec3 v = lerp(r.setup, t);
            worst = std::max(worst, max_component_lsb(r.result.trace[t].code, (0.5 * (3 - ref::dot(v, v))) * v, a));
        }
        EXPECT_LT(worst, 4.0) << "psi=" << psi;
    }
}

TEST(Lyon, ResidualIsWhatOneTaylorStepLeaves) {
    // One step maps a length x to x (3 - x^2) / 2, 1 - (3/8) e^2 + O(e^3) with e = 1 - x^2: the
    // worst is mid-line, where the interpolation of a 40 degree line has x = cos(20 deg).
    const ref::ArithConfig a = wide(40, 16);
    const FormRun r = run("lyon", a, 301, 40);
    const double x = std::cos(20 * M_PI / 180);
    EXPECT_NEAR(r.result.summary.max_norm_err, 1 - x * (3 - x * x) / 2, 16 * a.lsb());
}

TEST(Deering, TableLimitsTheLengthAndNotTheDirection) {
    // A cell of the table spans a relative width of 1/T in N.N, so 1/sqrt is off by at most
    // 1/(2T) relative at the cell edges; the direction is the interpolation's (<= 3/4 LSB per
    // component, over |lerp| >= cos(psi/2)) plus the 1/2 LSB output cut.
    for (int size : {16, 256, 4096}) {
        const ref::ArithConfig a = wide(40, 40);
        const FormRun r = run("deering:" + std::to_string(size), a, 257, 90);
        const double lsb = a.lsb();
        double worst_angle = 0, worst_length = 0;
        for (long long t = 0; t < 257; ++t) {
            const ref::Vec3 got = ref::decode_normal(r.result.trace[t].code, a);
            worst_angle = std::max(worst_angle, ref::angle_degrees(got, unit(lerp(r.setup, t))) * M_PI / 180);
            worst_length = std::max(worst_length, std::fabs(ref::norm(got) - 1));
        }
        EXPECT_LT(worst_angle, (0.75 * std::sqrt(3.0) / std::cos(M_PI / 4) + 0.5 * std::sqrt(3.0)) * lsb) << size;
        EXPECT_LE(worst_length, 1.0 / (2 * size) + 4 * lsb) << size;
        EXPECT_GT(worst_length, 1.0 / (8 * size)) << "the table, not the arithmetic, sets the length error";
        EXPECT_EQ(r.result.cost.table_bits, 40LL * size);
    }
}

TEST(LinearRenorm, IsTheRoundedNormalisedInterpolation) {
    for (double psi : {10.0, 90.0}) {
        const ref::ArithConfig a = wide(40, 16);
        const FormRun r = run("linear-renorm", a, 200, psi);
        const double bound = 0.5 + 0.75 * std::sqrt(3.0) / std::cos(psi / 2 * M_PI / 180);
        for (long long t = 0; t < 200; ++t)
            EXPECT_LE(max_component_lsb(r.result.trace[t].code, unit(lerp(r.setup, t)), a), bound);
    }
}

TEST(LinearRenorm, DeviatesFromSlerpByTheInterpolationsAngularSpeed) {
    // nlerp's angle from N_A at u = t/(n-1) is atan2(u sin psi, 1 - u + u cos psi) instead of u psi.
    const double psi = 120 * M_PI / 180;
    const FormRun r = run("linear-renorm", wide(40, 16), 401, 120);
    double expected = 0;
    for (int t = 0; t < 401; ++t) {
        const double u = t / 400.0;
        expected = std::max(expected, std::fabs(std::atan2(u * std::sin(psi), 1 - u + u * std::cos(psi)) - u * psi));
    }
    EXPECT_NEAR(r.result.summary.max_angle_deg, expected * 180 / M_PI, 1e-8);
}

TEST(Slerp, IsTheIdealRoundedToNearest) {
    for (int w : {8, 16, 30}) {
        const FormRun r = run("slerp", wide(w, 16), 100, 70);
        EXPECT_LE(r.result.summary.max_err_lsb, 0.5);
        EXPECT_GT(r.result.summary.max_err_lsb, 0.4) << "100 pixels should come near the half-LSB worst case";
    }
}
