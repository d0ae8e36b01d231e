// The cheaper forms (docs/exploration.md) against straightforward loops written here from their definitions
// (floor divisions on 128-bit integers, no shared code but the set-up and k's scaling), code for
// code; and error feedback's defining identity: the cuts' sum tracks the products' sum within
// one residual.
#include <gtest/gtest.h>

#include <cmath>

#include <normgen/explore/form_registry.hpp>
#include <normgen/explore/reinsch_form.hpp>
#include <normgen/explore/sweep.hpp>
#include <normgen/explore/sweep_grid.hpp>

using namespace normgen;
using namespace normgen::explore;

namespace {
using wide = ref::wide_t;

wide floor_div(wide a, wide b) { return a / b - ((a % b != 0) && ((a < 0) != (b < 0))); }
wide cut(wide value, int bits, ref::Rounding r) {
    if (bits <= 0) return value * (wide{1} << -bits);
    const wide unit = wide{1} << bits;
    return r == ref::Rounding::nearest ? floor_div(2 * value + unit, 2 * unit) : floor_div(value, unit);
}
ref::code_t wrap(wide v, int bits) {
    const wide m = wide{1} << bits;
    wide x = ((v % m) + m) % m;
    if (x >= m / 2) x -= m;
    return static_cast<ref::code_t>(x);
}

std::vector<std::array<ref::code_t, 3>> codes_of(const char* form_name, const ref::ArithConfig& a,
                                                 const LinePoint& line) {
    const auto form = make_form(form_name);
    const ref::LineSetup s = line_setup(line);
    const IdealLine ideal(s);
    const SweepResult r = run_point({s, ideal}, {form.get(), a}, 0.5, true);
    std::vector<std::array<ref::code_t, 3>> codes;
    for (const PixelTrace& p : r.trace) codes.push_back(p.code);
    return codes;
}

std::vector<LinePoint> some_lines(long long n) {
    std::vector<LinePoint> lines;
    for (const double psi : {0.0, 0.3, 4.4, 33.0, 120.0, 179.9})
        lines.push_back({n, psi, std::nullopt, psi_line_start(), psi_line_end(psi)});
    for (std::uint64_t k = 0; k < 6; ++k) {
        const auto [a, b] = random_pair(900 + k);
        lines.push_back({n, 0, k, a, b});
    }
    return lines;
}

const ref::Rounding roundings[] = {ref::Rounding::truncate, ref::Rounding::nearest};

TEST(FeedbackForm, EqualsItsDefinitionCodeForCode) {
    for (const ref::Rounding rounding : roundings)
        for (const int cin : {0, 1})
            for (const LinePoint& line : some_lines(200)) {
                ref::ArithConfig a;
                a.width = 20, a.cos_width = 22, a.rounding = rounding, a.carry_in = cin;
                const auto got = codes_of("feedback", a, line);
                const ref::LineSetup s = patent_setup(line_setup(line), a);
                const int frac = a.cos_frac_bits();
                for (int i = 0; i < 3; ++i) {
                    wide prev = s.n0[i], cur = s.n1[i], residual = 0, cut_sum = 0, product_sum = 0;
                    for (long long t = 2; t < line.pixels; ++t) {
                        const wide product = wide{s.cos_code} * 2 * cur + residual;
                        const wide kept = cut(product, frac, rounding);
                        residual = product - kept * (wide{1} << frac);
                        cut_sum += kept * (wide{1} << frac);
                        product_sum += wide{s.cos_code} * 2 * cur;
                        // The identity that makes it noise shaping: every cut so far sums to the exact products minus the last residual.
                        ASSERT_TRUE(product_sum - cut_sum == residual);
                        const wide next = wrap(kept - prev - 1 + cin, a.width);
                        ASSERT_EQ(got[static_cast<std::size_t>(t)][i], next) << "t " << t;
                        prev = cur;
                        cur = next;
                    }
                }
            }
}

TEST(ReinschScaledForm, EqualsItsDefinitionCodeForCode) {
    for (const ref::Rounding rounding : roundings)
        for (const int g : {0, 5, 12})
            for (const LinePoint& line : some_lines(300)) {
                ref::ArithConfig a;
                a.width = 22, a.cos_width = 12, a.rounding = rounding;
                const std::string name = "reinsch-scaled:" + std::to_string(g);
                const auto got = codes_of(name.c_str(), a, line);
                const ref::LineSetup s = patent_setup(line_setup(line), a);
                const double h = std::sin(s.phi / 2);
                const ScaledCoefficient k = scale_coefficient(4 * h * h, a.cos_width);
                for (int i = 0; i < 3; ++i) {
                    wide n = s.n1[i], d = (wide{s.n1[i]} - s.n0[i]) * (wide{1} << g);  // D on N's LSB / 2^G
                    for (long long t = 2; t < line.pixels; ++t) {
                        d = wrap(d - cut(wide{k.mantissa} * n, k.frac_bits - g, rounding), a.width + g);
                        n = wrap(n + cut(d, g, rounding), a.width);
                        ASSERT_EQ(got[static_cast<std::size_t>(t)][i], n) << name << " t " << t;
                    }
                }
            }
}

// With G = 0 the scaled form is Reinsch's own.
TEST(ReinschScaledForm, WithoutGuardBitsIsReinsch) {
    ref::ArithConfig a;
    a.width = 18, a.cos_width = 10;
    for (const LinePoint& line : some_lines(150))
        EXPECT_EQ(codes_of("reinsch-scaled:0", a, line), codes_of("reinsch", a, line));
}

// Error feedback and guard bits change how the rounding grows: at equal W, both beat their
// parent forms by far on a long small-angle line (the patent's worst case).
TEST(NewForms, GrowLinearlyWhereTheirParentsGrowQuadratically) {
    ref::ArithConfig a;
    a.width = 24, a.cos_width = 40, a.rounding = ref::Rounding::nearest, a.carry_in = 1;
    const LinePoint line{2048, 4.4, std::nullopt, psi_line_start(), psi_line_end(4.4)};
    auto error = [&](const char* name) {
        const auto form = make_form(name);
        const ref::LineSetup s = line_setup(line);
        const IdealLine ideal(s);
        return run_point({s, ideal}, {form.get(), a}, 0.5, false).summary.max_err_shade8_lsb;
    };
    EXPECT_LT(error("feedback"), error("patent") / 5);
    EXPECT_LT(error("reinsch-scaled:12"), error("reinsch") / 5);
}
}  // namespace
