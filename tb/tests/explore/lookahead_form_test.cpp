// The look-ahead forms (docs/exploration.md, "Look-ahead forms"; docs/error-bound.md): their codes
// against the definition and against the patent form at K = 1, short lines that are all loads, the
// bound per sub-sequence, the depth model and the chooser's objectives.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include <normgen/explore/adversarial_search.hpp>
#include <normgen/explore/depth_model.hpp>
#include <normgen/explore/form_registry.hpp>
#include <normgen/explore/ideal_line.hpp>
#include <normgen/explore/lookahead_form.hpp>
#include <normgen/explore/sweep.hpp>
#include <normgen/explore/width_chooser.hpp>
#include <normgen/ref/datapath.hpp>

using namespace normgen;
using namespace normgen::explore;

namespace {
ref::ArithConfig arith(int w, int c, ref::Rounding r = ref::Rounding::nearest, int cin = 1) {
    ref::ArithConfig a;
    a.width = w, a.cos_width = c, a.rounding = r, a.carry_in = cin;
    return a;
}

std::vector<std::array<ref::code_t, 3>> codes(const Form& form, const ref::ArithConfig& a, const LinePoint& line) {
    const ref::LineSetup setup = line_setup(line);
    const IdealLine ideal(setup);
    const SweepResult r = run_point({setup, ideal}, {&form, a}, 0.5, true);
    std::vector<std::array<ref::code_t, 3>> out;
    for (const PixelTrace& px : r.trace) out.push_back(px.code);
    return out;
}

LinePoint pair_line(std::uint64_t seed, long long pixels) {
    LinePoint line;
    line.pixels = pixels;
    std::tie(line.na, line.nb) = random_pair(seed);
    return line;
}

// The definition written out: loads N(0) .. N(2K-1) the nearest codes of the ideal, then
// N(t) = slice_step(N(t-2K), N(t-K)) with register 13 = nearest code of cos(K phi).
std::vector<std::array<ref::code_t, 3>> by_definition(int k, const ref::ArithConfig& a, const LinePoint& line) {
    const ref::LineSetup setup = line_setup(line);
    const IdealLine ideal(setup);
    const ref::code_t cos_code = ref::quantize(std::cos(k * setup.phi), a.cos_frac_bits(), 0, a.cos_max_code());
    std::vector<std::array<ref::code_t, 3>> n;
    for (long long t = 0; t < line.pixels; ++t) {
        if (t < 2 * k) {
            n.push_back(quantize_normal(ideal.vec(t), a));
            continue;
        }
        std::array<ref::code_t, 3> next{};
        for (int i = 0; i < 3; ++i) next[i] = ref::slice_step(n[t - 2 * k][i], n[t - k][i], cos_code, a).next;
        n.push_back(next);
    }
    return n;
}
}  // namespace

TEST(LookaheadForm, OneIsThePatentFormCodeForCode) {
    const auto patent = make_form("patent"), one = make_form("lookahead:1");
    for (const auto& a : {arith(20, 22), arith(16, 16, ref::Rounding::truncate, 0), arith(30, 32)})
        for (std::uint64_t seed = 1; seed <= 20; ++seed) {
            const LinePoint line = pair_line(seed, 3 + static_cast<long long>(seed * 37 % 400));
            ASSERT_EQ(codes(*one, a, line), codes(*patent, a, line)) << "seed " << seed;
        }
}

TEST(LookaheadForm, IsTheDefinitionsInterleavedRecurrences) {
    for (const int k : {2, 3, 4, 8, 16})
        for (const auto& a :
             {arith(18, 20), arith(22, 19, ref::Rounding::truncate, 0), arith(12, 10, ref::Rounding::nearest, 0)})
            for (std::uint64_t seed = 1; seed <= 12; ++seed) {
                const LinePoint line = pair_line(100 * k + seed, 2 + static_cast<long long>(seed * 53 % 300));
                ASSERT_EQ(codes(LookaheadForm(k), a, line), by_definition(k, a, line)) << "K " << k << " seed " << seed;
            }
}

// A line of at most 2K pixels is its set-up: every pixel the nearest code, within the set-up bound.
TEST(LookaheadForm, ShortLinesAreAllLoads) {
    const LookaheadForm form(8);
    const ref::ArithConfig a = arith(14, 12);
    for (long long m = 3; m <= 16; ++m) {
        const LineError e = measure_line(form, a, {psi_line_start(), psi_line_end(170), m});
        const auto bound = form.error_bound(a, exact_length(m, {e.psi_deg, e.psi_deg}));
        EXPECT_LE(e.shade8, bound->shade8());
        EXPECT_LE(bound->normal, std::sqrt(3.0) * a.lsb() / 2 * (1 + 1e-9) + 2e-12) << "m " << m;
    }
}

// Each sub-sequence takes ceil(n / K) steps of angle K phi: the bound shrinks with K at equal widths.
TEST(LookaheadForm, BoundShrinksWithK) {
    const ref::ArithConfig a = arith(24, 26);
    const BoundDomain d{3, 1024, {0, 179.9}, 0.5};
    double previous = make_form("patent")->error_bound(a, d)->normal;
    for (const int k : {2, 4, 8}) {
        const double b = LookaheadForm(k).error_bound(a, d)->normal;
        EXPECT_LT(b, previous) << "K " << k;
        previous = b;
    }
}

TEST(LookaheadForm, RegistryNamesAndLimits) {
    EXPECT_EQ(make_form("lookahead:4")->name(), "lookahead:4");
    EXPECT_THROW(make_form("lookahead"), std::exception);
    EXPECT_THROW(make_form("lookahead:0"), std::exception);
    EXPECT_THROW(make_form("lookahead:65"), std::exception);
}

// The pipeline's stages split C's bits evenly, the last never larger; deeper K, shallower stages.
TEST(DepthModel, StagesAndRates) {
    for (const int c : {6, 7, 23, 32})
        for (const int k : {1, 2, 3, 4, 8}) {
            const auto bits = lookahead_stage_bits(c, k);
            int sum = 0;
            for (const int b : bits) sum += b;
            EXPECT_EQ(sum, c);
            EXPECT_LE(*std::max_element(bits.begin(), bits.end()) - *std::min_element(bits.begin(), bits.end()), 1);
            EXPECT_LE(bits.back(), bits.front());
        }
    const ref::ArithConfig a = arith(26, 28);
    const double patent = lookahead_depth_levels(a, 1);
    EXPECT_DOUBLE_EQ(make_form("patent")->cost(a, 256).depth_levels, patent);
    for (const int k : {2, 4, 8}) EXPECT_LT(lookahead_depth_levels(a, k), patent) << "K " << k;
    EXPECT_LT(lookahead_depth_levels(arith(20, 23), 8), lookahead_depth_levels(arith(22, 25), 4));  // fewer bits at K 8
    Cost c;
    c.depth_levels = 50;
    const Throughput t = throughput(c);
    EXPECT_DOUBLE_EQ(t.clock_mhz, 1e6 / (50 * gate_delay_ps + register_overhead_ps));
    EXPECT_DOUBLE_EQ(t.normals_per_s, t.clock_mhz * 1e6);
    for (const char* name : {"patent", "feedback", "reinsch", "reinsch-scaled:12", "restart:16", "lookahead:4", "lyon",
                             "deering:256", "linear-renorm", "slerp"})
        EXPECT_GT(make_form(name)->cost(a, 256).depth_levels, 0) << name;
}

// --objective: the certified answer is the best certified candidate by the objective's figure.
TEST(WidthChooser, ObjectivesPickTheBestCertifiedCandidate) {
    const LookaheadForm form(4);
    const BoundDomain d{3, 64, {0, 179.9}, 0.5};
    const std::vector<Candidate> all = candidates(form, d, true, 2);
    const WidthTarget target{0.5, std::nullopt};
    const auto area = cheapest_certified(ordered_for(all, Objective::area), target);
    const auto rate = cheapest_certified(ordered_for(all, Objective::rate), target);
    const auto per_rate = cheapest_certified(ordered_for(all, Objective::area_per_rate), target);
    ASSERT_TRUE(area && rate && per_rate);
    EXPECT_EQ(area->total_cost_ge, cheapest_certified(all, target)->total_cost_ge);
    for (const Candidate& k : all) {
        if (!k.bound || !target.met_by(*k.bound)) continue;
        EXPECT_GE(area->total_cost_ge, 0);
        EXPECT_LE(area->total_cost_ge, k.total_cost_ge);
        EXPECT_GE(throughput(rate->cost).normals_per_s, throughput(k.cost).normals_per_s);
        EXPECT_LE(per_rate->total_cost_ge / throughput(per_rate->cost).normals_per_s,
                  k.total_cost_ge / throughput(k.cost).normals_per_s);
    }
    EXPECT_THROW(parse_objective("speed"), std::exception);
    EXPECT_EQ(to_string(parse_objective("area-per-rate")), "area-per-rate");
}
