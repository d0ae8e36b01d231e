// The proven bound (docs/error-bound.md) against measured errors: random lines, small-psi lines in
// random planes, dense lines in the search's planes and the adversarial search's worst line.
// No line may exceed the bound at its own psi, nor the bound over the whole range.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include <normgen/explore/adversarial_search.hpp>
#include "tests/explore/bound_case.hpp"
#include <normgen/explore/error_bound.hpp>
#include <normgen/explore/form_registry.hpp>
#include <normgen/explore/sweep_grid.hpp>
#include <normgen/explore/width_chooser.hpp>

using namespace normgen;
using namespace normgen::explore;

namespace {
using test::BoundCase;
using test::case_name;

const BoundCase bound_cases[] = {
    {"patent", 20, 22, ref::Rounding::nearest, 1, 64},
    {"patent", 20, 22, ref::Rounding::truncate, 1, 64},
    {"patent", 22, 22, ref::Rounding::nearest, 0, 64},
    {"patent", 22, 22, ref::Rounding::truncate, 0, 64},
    {"patent", 25, 26, ref::Rounding::nearest, 1, 256},
    {"patent", 16, 14, ref::Rounding::truncate, 1, 16},
    {"restart:16", 16, 20, ref::Rounding::nearest, 1, 256},
    {"restart:8", 14, 16, ref::Rounding::truncate, 0, 100},
    {"reinsch", 22, 12, ref::Rounding::nearest, 1, 256},
    {"reinsch", 20, 8, ref::Rounding::truncate, 1, 128},
    {"slerp", 10, 16, ref::Rounding::nearest, 1, 64},
    {"feedback", 18, 24, ref::Rounding::nearest, 1, 256},
    {"feedback", 20, 22, ref::Rounding::truncate, 0, 64},
    {"reinsch-scaled:8", 18, 10, ref::Rounding::nearest, 1, 256},
    {"reinsch-scaled:3", 18, 9, ref::Rounding::truncate, 1, 128},
    {"lookahead:2", 20, 22, ref::Rounding::nearest, 1, 256},
    {"lookahead:4", 18, 17, ref::Rounding::truncate, 0, 128},
    {"lookahead:8", 17, 19, ref::Rounding::nearest, 1, 256},
};

std::vector<TestLine> random_lines(std::size_t count, std::uint64_t seed) {
    std::vector<TestLine> lines;
    for (std::size_t k = 0; k < count; ++k) {
        const auto [a, b] = random_pair(seed + k);
        lines.push_back({a, b});
    }
    const auto small = random_small_psi_lines(static_cast<long long>(count), seed, {0, 179.9}, 0);
    lines.insert(lines.end(), small.begin(), small.end());
    return lines;
}

class BoundHolds : public testing::TestWithParam<BoundCase> {
protected:
    // Every line within the bound at its own psi, which is within the bound over [0, 179.9].
    void check_lines(const std::vector<TestLine>& lines) {
        const BoundCase& c = GetParam();
        const auto form = make_form(c.form);
        const ref::ArithConfig a = c.arith();
        const auto whole = form->error_bound(a, exact_length(c.pixels, {0, 179.9}));
        ASSERT_TRUE(whole && std::isfinite(whole->normal)) << "the case must have a finite bound";
        double worst_ratio = 0;
        for (const TestLine& line : lines) {
            const LineError e = measure_line(*form, a, c.pixels, line);
            const auto own = form->error_bound(a, exact_length(c.pixels, {e.psi_deg, e.psi_deg}));
            ASSERT_TRUE(own.has_value());
            ASSERT_LE(e.shade8, own->shade8()) << "psi " << e.psi_deg;
            ASSERT_LE(e.degrees, own->degrees()) << "psi " << e.psi_deg;
            ASSERT_LE(own->normal, whole->normal * (1 + 1e-12)) << "psi " << e.psi_deg;
            worst_ratio = std::max(worst_ratio, e.shade8 / own->shade8());
        }
        RecordProperty("worst_ratio_to_bound", std::to_string(worst_ratio));
    }
};

TEST_P(BoundHolds, OnRandomAndSmallPsiLines) { check_lines(random_lines(150, 11)); }

TEST_P(BoundHolds, OnDenseLinesOfTheSearchPlanes) { check_lines(dense_lines({0, 179.9}, 0, 0.2)); }

TEST_P(BoundHolds, OnTheAdversarialSearchsWorstLine) {
    const BoundCase& c = GetParam();
    const auto form = make_form(c.form);
    SearchOptions o;
    o.density = 0.5;
    o.random_pairs = 500;
    o.local_evaluations = 150;
    const SearchResult r = adversarial_search(*form, c.arith(), c.pixels, o);
    check_lines({r.worst.line});
}

INSTANTIATE_TEST_SUITE_P(Forms, BoundHolds, testing::ValuesIn(bound_cases), case_name);

class RegressionBoundHolds : public BoundHolds {};
// 10^5 lines in all: about 6,700 per case.
TEST_P(RegressionBoundHolds, OnManyRandomLines) { check_lines(random_lines(3340, 1000)); }
INSTANTIATE_TEST_SUITE_P(Forms, RegressionBoundHolds, testing::ValuesIn(bound_cases), case_name);

// The search reaches most of the patent's bound: the bound is not loose by more than a bit.
TEST(BoundTightness, SearchReachesMostOfThePatentBound) {
    const auto form = make_form("patent");
    const BoundCase c = bound_cases[4];
    SearchOptions o;
    o.threads = 2;
    const SearchResult r = adversarial_search(*form, c.arith(), c.pixels, o);
    const double bound = form->error_bound(c.arith(), exact_length(c.pixels, {0, 179.9}))->shade8();
    EXPECT_GT(r.worst.shade8, 0.75 * bound);
    EXPECT_LE(r.worst.shade8, bound);
}

// u_j bounds |U_j(cos theta)| for theta in the interval, against the recurrence in long double.
TEST(ChebyshevSums, BoundEveryUjOnRandomIntervals) {
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> angle(0, 3.14159265358979 / 2), width(0, 1e-3);
    for (int k = 0; k < 200; ++k) {
        const double lo = k % 4 == 0 ? angle(rng) * 1e-4 : angle(rng), hi = lo + width(rng) * (k % 3);
        const long long n = 2 + static_cast<long long>(rng() % 600);
        const ChebyshevSums s = chebyshev_u_sums(n, lo, hi);
        long double sum = 0, max_pair = 1;
        for (const double theta : {lo, (lo + hi) / 2, hi}) {
            const long double x = std::cos(static_cast<long double>(theta));
            long double u_prev = 0, u = 1, total = 0;  // U_{-1}, U_0
            for (long long j = 0; j + 2 <= n; ++j) {
                if (j + 3 <= n) total += std::fabs(u);
                if (j > 0) max_pair = std::max(max_pair, std::fabs(u) + std::fabs(u_prev));
                const long double next = 2 * x * u - u_prev;
                u_prev = u;
                u = next;
            }
            sum = std::max(sum, total);
        }
        EXPECT_LE(static_cast<double>(sum), s.sum * (1 + 1e-12)) << lo << " " << hi << " n " << n;
        EXPECT_LE(static_cast<double>(max_pair), s.max_pair * (1 + 1e-12)) << lo << " " << hi << " n " << n;
    }
}

// At psi -> 0 every U_j(1) = j + 1 is reached: the sums are the t^2/2 worst case exactly.
TEST(ChebyshevSums, AtThetaZeroAreTheIntegers) {
    const ChebyshevSums s = chebyshev_u_sums(100, 0, 0);
    EXPECT_NEAR(s.sum, 98.0 * 99 / 2, 1e-6);
    EXPECT_NEAR(s.max_pair, 99 + 98, 1e-9);
}

// Forms without a derivation say so rather than guess.
TEST(ErrorBound, LerpFormsHaveNone) {
    for (const char* name : {"lyon", "deering:256", "linear-renorm"})
        EXPECT_FALSE(make_form(name)->error_bound(ref::ArithConfig{}, exact_length(64, {0, 10})).has_value()) << name;
}

// Too few bits for the no-wrap assumption: no bound at all, not a small one.
TEST(ErrorBound, InfiniteWhereARegisterCouldWrap) {
    ref::ArithConfig a;
    a.width = 8;
    a.cos_width = 8;
    EXPECT_TRUE(std::isinf(make_form("patent")->error_bound(a, exact_length(4096, {0, 179.9}))->normal));
}
}  // namespace

namespace {
// Every certified answer for n = 64, 256, 1024, 4096 at 0.5 shade LSB over spans of 3..n holds on
// lines the search never saw (fresh seeds, small psi in random planes), at random lengths 3..n and
// at n itself.
TEST(RegressionCertifiedAnswers, HoldOnLinesTheSearchNeverSawAtEveryLength) {
    for (const char* name : {"patent", "feedback", "reinsch", "reinsch-scaled:12", "restart:16", "slerp", "lookahead:2",
                             "lookahead:4", "lookahead:8"})
        for (const long long n : {64LL, 256LL, 1024LL, 4096LL}) {
            const auto form = make_form(name);
            const auto chosen =
                cheapest_certified(candidates(*form, BoundDomain{3, n, {0, 179.9}, 0.5}, true), {0.5, std::nullopt});
            ASSERT_TRUE(chosen.has_value()) << name << " n " << n;
            std::mt19937_64 rng(4242 + static_cast<std::uint64_t>(n));
            std::uniform_real_distribution<double> log_length(std::log(3.0), std::log(static_cast<double>(n) + 1));
            double worst = 0;
            long long k = 0;
            for (const TestLine& line : random_lines(n >= 4096 ? 400 : 1500, 777000 + static_cast<std::uint64_t>(n))) {
                const long long m =
                    k++ % 4 == 0 ? n : std::clamp(static_cast<long long>(std::exp(log_length(rng))), 3LL, n);
                const LineError e = measure_line(*form, chosen->arith, m, line);
                worst = std::max(worst, e.shade8);
                ASSERT_LE(e.shade8, chosen->bound->shade8())
                    << name << " n " << n << " m " << m << " psi " << e.psi_deg;
            }
            ASSERT_LE(worst, 0.5) << name << " n " << n;
        }
}
}  // namespace
