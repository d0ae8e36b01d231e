// A device sized for n pixels draws every span of 3..n pixels, and its set-up unit delivers
// codes within a stated error: the bound over that domain (docs/error-bound.md, "Every span up to
// n") against measured errors at short and random lengths and with perturbed loads; the search
// tries the short spans and the dense band; the chooser's answers over the domain.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <normgen/explore/adversarial_search.hpp>
#include "tests/explore/bound_case.hpp"
#include <normgen/explore/error_bound.hpp>
#include <normgen/explore/form_registry.hpp>
#include <normgen/explore/patent_form.hpp>
#include <normgen/explore/sweep_grid.hpp>
#include <normgen/explore/width_chooser.hpp>

using namespace normgen;
using namespace normgen::explore;

namespace {
ref::ArithConfig arith(int w, int c, ref::Rounding r = ref::Rounding::nearest, int cin = 1) {
    ref::ArithConfig a;
    a.width = w, a.cos_width = c, a.rounding = r, a.carry_in = cin;
    return a;
}

constexpr PsiRange whole{0, 179.9};

// Every (m, psi) of the domain lies in an interval whose span reaches m.
TEST(SpanDomain, IntervalsCoverEveryLengthAndAngle) {
    const BoundDomain d{3, 700, {0.5, 120}, 0.5};
    const std::vector<PhiInterval> intervals = phi_intervals(d);
    std::mt19937_64 rng(3);
    for (int k = 0; k < 20000; ++k) {
        const long long m = 3 + static_cast<long long>(rng() % 698);
        const double psi =
            (0.5 + (120 - 0.5) * std::ldexp(static_cast<double>(rng() >> 11), -53)) * 3.14159265358979323846 / 180;
        const double phi = psi / static_cast<double>(m - 1);
        bool covered = false;
        for (const PhiInterval& i : intervals) covered |= phi >= i.lo && phi <= i.hi && i.span >= m;
        ASSERT_TRUE(covered) << "m " << m << " psi " << psi;
    }
}

// The line of the domain issue: restart:16 at W 19 / C 6 was certified for n = 1024 on lines of
// 1024 pixels only; at 16 pixels it is 143 shade LSB off. Over 3..1024 its bound says so.
TEST(SpanDomain, ShortSpanOfACoarseCoefficientIsBounded) {
    const auto form = make_form("restart:16");
    const ref::ArithConfig a = arith(19, 6);
    const TestLine line{{0, 0, 1}, {0.06293439140386105, 0, -0.9980176663659945}, 16};
    const LineError e = measure_line(*form, a, line);
    EXPECT_GT(e.shade8, 100);
    const auto exact = form->error_bound(a, exact_length(1024, whole));
    const auto spans = form->error_bound(a, BoundDomain{3, 1024, whole, 0.5});
    ASSERT_TRUE(exact && spans);
    EXPECT_LT(exact->shade8(), 0.5);  // what made it the old answer
    EXPECT_GE(spans->shade8(), e.shade8);
    // The chooser's answer over the domain holds on that line at every length of the issue.
    const auto chosen =
        cheapest_certified(candidates(*form, BoundDomain{3, 1024, whole, 0.5}, true), {0.5, std::nullopt});
    ASSERT_TRUE(chosen);
    for (const long long m : {16LL, 256LL, 700LL, 1024LL})
        EXPECT_LE(measure_line(*form, chosen->arith, {line.na, line.nb, m}).shade8, 0.5) << m;
}

using DomainCase = test::BoundCase;
using test::case_name;

// Coarse coefficients on purpose: their error lives on the short spans.
const DomainCase domain_cases[] = {
    {"patent", 20, 18, ref::Rounding::nearest, 1, 256},
    {"patent", 18, 16, ref::Rounding::truncate, 1, 64},
    {"restart:16", 19, 10, ref::Rounding::nearest, 1, 1024},
    {"restart:8", 16, 8, ref::Rounding::truncate, 1, 300},
    {"reinsch", 20, 8, ref::Rounding::nearest, 1, 256},
    {"feedback", 20, 18, ref::Rounding::nearest, 1, 128},
    {"reinsch-scaled:8", 18, 8, ref::Rounding::nearest, 1, 256},
    {"slerp", 10, 16, ref::Rounding::nearest, 1, 64},
    {"lookahead:4", 18, 14, ref::Rounding::nearest, 1, 256},
    {"lookahead:8", 18, 13, ref::Rounding::truncate, 1, 512},
};

class SpanBoundHolds : public testing::TestWithParam<DomainCase> {
protected:
    // Lines of random lengths 3..n (every length to 10 included): each within its own bound (its
    // length, its psi), which is within the bound over the domain.
    void check(long long count, std::uint64_t seed) {
        const DomainCase& c = GetParam();
        const auto form = make_form(c.form);
        const ref::ArithConfig a = c.arith();
        const auto whole_domain = form->error_bound(a, BoundDomain{3, c.pixels, whole, 0.5});
        ASSERT_TRUE(whole_domain && std::isfinite(whole_domain->normal)) << "the case must have a finite bound";
        std::mt19937_64 rng(seed);
        std::uniform_real_distribution<double> log_length(std::log(3.0), std::log(static_cast<double>(c.pixels) + 1));
        double worst_ratio = 0;
        for (long long k = 0; k < count; ++k) {
            const auto [na, nb] = k % 2 ? random_pair(seed + static_cast<std::uint64_t>(k)) : [&] {
                const auto l = random_small_psi_lines(1, seed + static_cast<std::uint64_t>(k), whole, 0);
                return std::make_pair(l[0].na, l[0].nb);
            }();
            const long long m =
                k < 8 ? 3 + k : std::clamp(static_cast<long long>(std::exp(log_length(rng))), 3LL, c.pixels);
            const LineError e = measure_line(*form, a, {na, nb, m});
            const auto own = form->error_bound(a, exact_length(m, {e.psi_deg, e.psi_deg}));
            ASSERT_TRUE(own.has_value());
            ASSERT_LE(e.shade8, own->shade8()) << "m " << m << " psi " << e.psi_deg;
            ASSERT_LE(own->normal, whole_domain->normal * (1 + 1e-12)) << "m " << m << " psi " << e.psi_deg;
            worst_ratio = std::max(worst_ratio, e.shade8 / whole_domain->shade8());
        }
        RecordProperty("worst_ratio_to_bound", std::to_string(worst_ratio));
    }
};

TEST_P(SpanBoundHolds, OnLinesOfRandomLengths) { check(400, 21); }

// The search's worst line over the domain is within the bound, at the length it names.
TEST_P(SpanBoundHolds, OnTheSearchsWorstLine) {
    const DomainCase& c = GetParam();
    const auto form = make_form(c.form);
    const ref::ArithConfig a = c.arith();
    const BoundDomain d{3, c.pixels, whole, 0.5};
    const auto bound = form->error_bound(a, d);
    SearchOptions o;
    o.min_pixels = 3;
    o.density = 0.25;
    o.random_pairs = 300;
    o.local_evaluations = 100;
    o.probes = {*bound};
    const SearchResult r = adversarial_search(*form, a, c.pixels, o);
    EXPECT_LE(r.worst.shade8, bound->shade8());
    EXPECT_GE(r.worst.line.pixels, 3);
    EXPECT_LE(r.worst.line.pixels, c.pixels);
    EXPECT_DOUBLE_EQ(measure_line(*form, a, r.worst.line).shade8, r.worst.shade8);
}

INSTANTIATE_TEST_SUITE_P(Forms, SpanBoundHolds, testing::ValuesIn(domain_cases), case_name);

class RegressionSpanBoundHolds : public SpanBoundHolds {};
// 10^5 lines of random lengths in all.
TEST_P(RegressionSpanBoundHolds, OnManyLinesOfRandomLengths) { check(12500, 4000); }
INSTANTIATE_TEST_SUITE_P(Forms, RegressionSpanBoundHolds, testing::ValuesIn(domain_cases), case_name);

// A faithful set-up (every load within 1 LSB: the floor or the ceiling of the exact value) stays
// within the bound for setup_error_lsb = 1, which exceeds the correctly rounded one.
TEST(SetupError, FaithfulLoadsStayWithinTheirBound) {
    const ref::ArithConfig a = arith(20, 18);
    const BoundDomain faithful{3, 128, whole, 1.0};
    const double bound = PatentForm().error_bound(a, faithful)->shade8();
    EXPECT_GT(bound, PatentForm().error_bound(a, BoundDomain{3, 128, whole, 0.5})->shade8());
    std::mt19937_64 rng(8);
    double worst = 0;
    for (int k = 0; k < 600; ++k) {
        const auto [na, nb] = random_pair(900 + static_cast<std::uint64_t>(k));
        const long long m = 3 + static_cast<long long>(rng() % 126);
        const ref::LineSetup s = patent_setup(na, nb, m, a);
        const IdealLine ideal(s);
        // Each load the floor or the ceiling of its exact value, at random.
        auto faithful_code = [&](double value, int frac_bits) {
            const double scaled = std::ldexp(value, frac_bits);
            return static_cast<ref::code_t>(rng() % 2 ? std::floor(scaled) : std::ceil(scaled));
        };
        std::array<ref::code_t, 3> n0{}, n1{};
        const double v0[3] = {ideal.vec(0).x, ideal.vec(0).y, ideal.vec(0).z},
                     v1[3] = {ideal.vec(1).x, ideal.vec(1).y, ideal.vec(1).z};
        for (int i = 0; i < 3; ++i) {
            n0[i] = faithful_code(v0[i], a.frac_bits());
            n1[i] = faithful_code(v1[i], a.frac_bits());
        }
        const ref::code_t cos_code = faithful_code(std::cos(s.phi), a.cos_frac_bits());
        LineMetrics metrics(ideal, a.frac_bits(), 0.5);
        metrics.add(0, n0, false);
        metrics.add(1, n1, false);
        run_recurrence(n0, n1, cos_code, 1, m, a, metrics);
        const double e = metrics.summary().max_err_shade8_lsb;
        worst = std::max(worst, e);
        ASSERT_LE(e, bound) << "m " << m;
    }
    RecordProperty("worst_ratio_to_bound", std::to_string(worst / bound));
}

// The set-up term is E times the correctly rounded one; loads pushed apart (N(0) the floor, N(1)
// the ceiling of their exact values) on the shortest spans, where that term dominates, stay within
// the bound for E = 1.
TEST(SetupError, OppositeFaithfulLoadsOnShortSpansStayWithinTheirBound) {
    const ref::ArithConfig a = arith(20, 30);
    const auto half = PatentForm().error_bound(a, BoundDomain{3, 6, whole, 0.5});
    const auto faithful = PatentForm().error_bound(a, BoundDomain{3, 6, whole, 1.0});
    EXPECT_NEAR(faithful->setup, 2 * half->setup, 1e-9 * faithful->setup);
    double worst = 0;
    for (int k = 0; k < 3000; ++k) {
        const auto lines = random_small_psi_lines(1, 5000 + static_cast<std::uint64_t>(k), whole, 0);
        const long long m = 3 + k % 4;
        const ref::LineSetup s = patent_setup(lines[0].na, lines[0].nb, m, a);
        const IdealLine ideal(s);
        std::array<ref::code_t, 3> n0{}, n1{};
        for (int i = 0; i < 3; ++i) {
            n0[i] = static_cast<ref::code_t>(std::floor(std::ldexp(ref::component(ideal.vec(0), i), a.frac_bits())));
            n1[i] = static_cast<ref::code_t>(std::ceil(std::ldexp(ref::component(ideal.vec(1), i), a.frac_bits())));
        }
        LineMetrics metrics(ideal, a.frac_bits(), 0.5);
        metrics.add(0, n0, false);
        metrics.add(1, n1, false);
        run_recurrence(n0, n1, s.cos_code, 1, m, a, metrics);
        const double e = metrics.summary().max_err_shade8_lsb;
        worst = std::max(worst, e);
        ASSERT_LE(e, faithful->shade8()) << "m " << m;
    }
    RecordProperty("worst_over_half_lsb_bound", std::to_string(worst / half->shade8()));
}

// The dense band the patent's error peaks in: every 0.01 degree from 0 to 3 in each plane.
TEST(AdversarialSearch, DenseBandHoldsEveryHundredthDegreeBelowThree) {
    const std::vector<TestLine> lines = dense_lines(whole, 64, 1);
    const std::size_t planes = 6, per_plane = lines.size() / planes;
    ASSERT_EQ(lines.size() % planes, 0u);
    for (std::size_t p = 0; p < planes; ++p)
        for (int k = 0; k <= 300; ++k) {
            const TestLine& l = lines[p * per_plane + static_cast<std::size_t>(k)];
            EXPECT_NEAR(ref::angle_degrees(l.na, l.nb), 0.01 * k, 1e-6) << "plane " << p << " k " << k;
            EXPECT_EQ(l.pixels, 64);
        }
}

// Over a domain the search tries every span to 8 pixels, then doubling, each at an eighth of the
// dense angles in every plane, and the longest.
TEST(AdversarialSearch, TriesTheShortSpans) {
    EXPECT_EQ(short_spans(3, 200), (std::vector<long long>{3, 4, 5, 6, 7, 8, 16, 32, 64, 128}));
    SearchOptions o;
    o.min_pixels = 3;
    const std::vector<TestLine> lines = search_lines(arith(20, 20), 200, o);
    for (const long long m : short_spans(3, 200)) {
        const auto dense = dense_lines(o.psi, m, o.density / 8);
        const auto count = std::count_if(lines.begin(), lines.end(), [&](const TestLine& l) { return l.pixels == m; });
        EXPECT_GE(count, static_cast<long>(dense.size())) << m;
    }
    EXPECT_TRUE(std::any_of(lines.begin(), lines.end(), [&](const TestLine& l) { return l.pixels == 200; }));
    EXPECT_TRUE(
        std::all_of(lines.begin(), lines.end(), [&](const TestLine& l) { return l.pixels >= 3 && l.pixels <= 200; }));
}

// The search's answer does not depend on its threads: the same worst line, the same count of
// lines tried and the same verdict on 1, 2 and 4 threads, run after run, whether it stops at the
// first break (many lines break a 12-bit device) or tries every line.
TEST(AdversarialSearch, SameAnswerOnAnyNumberOfThreads) {
    const auto form = make_form("patent");
    for (const bool stop_at_break : {true, false}) {
        SearchOptions o;
        o.psi = {10, 120};
        o.min_pixels = 5;
        o.seed = 3;
        o.density = 0.05;
        o.random_pairs = 200;
        o.local_starts = 2;
        o.local_evaluations = 40;
        o.stop_at_break = stop_at_break;
        o.target.shade8 = 0.5;
        o.threads = 1;
        const SearchResult one = adversarial_search(*form, arith(12, 12), 12, o);
        ASSERT_TRUE(one.broken) << "a 12-bit device is expected to break the 0.5 target";
        for (const int threads : {2, 4})
            for (int run = 0; run < 5; ++run) {
                o.threads = threads;
                const SearchResult r = adversarial_search(*form, arith(12, 12), 12, o);
                EXPECT_EQ(r.lines_tried, one.lines_tried)
                    << threads << " threads, run " << run << ", stop " << stop_at_break;
                EXPECT_EQ(r.broken, one.broken);
                EXPECT_EQ(r.worst.shade8, one.worst.shade8) << threads << " threads, run " << run;
                EXPECT_EQ(r.worst.line.pixels, one.worst.line.pixels);
                EXPECT_EQ(r.worst.line.na.x, one.worst.line.na.x);
                EXPECT_EQ(r.worst.line.nb.y, one.worst.line.nb.y);
            }
    }
}

// Where no cheaper configuration survives the search, the unbroken answer is the certified one
// itself: the scan goes on through candidates as dear as the certified one.
TEST(WidthChooser, UnbrokenMayBeTheCertifiedAnswer) {
    const auto form = make_form("slerp");
    WidthQuery q;
    q.form = form.get();
    q.domain = {3, 16, whole, 0.5};
    q.target = {0.5, std::nullopt};
    q.search.density = 0.05;
    q.search.random_pairs = 0;
    q.search.local_starts = 0;
    const auto answers = choose_widths(q);
    ASSERT_TRUE(answers[0].choice && answers[1].choice);
    EXPECT_EQ(answers[1].choice->arith.width, answers[0].choice->arith.width);
    EXPECT_EQ(answers[1].choice->total_cost_ge, answers[0].choice->total_cost_ge);
}

// Answers over 3..n cover n - 1 too: the certified answer for n holds at every shorter span.
TEST(WidthChooser, CertifiedOverTheDomainHoldsBelowN) {
    const auto form = make_form("patent");
    const BoundDomain d{3, 96, whole, 0.5};
    const auto chosen = cheapest_certified(candidates(*form, d, true), {0.5, std::nullopt});
    ASSERT_TRUE(chosen);
    for (const long long m : {3LL, 4LL, 17LL, 95LL})
        EXPECT_LE(form->error_bound(chosen->arith, BoundDomain{3, m, whole, 0.5})->normal,
                  chosen->bound->normal * (1 + 1e-12))
            << m;
}
}  // namespace
