// The width chooser against brute-force scans: the certified answer is the cheapest configuration
// of the whole grid whose bound meets the target, the unbroken one the cheapest that a fixed set
// of lines does not break.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <normgen/explore/form_registry.hpp>
#include <normgen/explore/gate_cost.hpp>
#include <normgen/explore/setup_unit_cost.hpp>
#include <normgen/explore/width_chooser.hpp>

using namespace normgen;
using namespace normgen::explore;

namespace {
// The search cut down to a fixed, small set of dense lines: deterministic and quick.
SearchOptions fixed_lines() {
    SearchOptions o;
    o.density = 0.05;
    o.random_pairs = 0;
    o.local_starts = 0;
    return o;
}

// The scan prices each grid point itself: the datapath, its external unit (price_setup_unit of
// the form's set-up needs), and the bound at the error that unit proves (the candidate's domain).
TEST(WidthChooser, CertifiedIsTheCheapestBoundWithinTargetOfTheWholeGrid) {
    for (const char* name : {"patent", "reinsch", "restart:16"}) {
        const auto form = make_form(name);
        const BoundDomain domain = exact_length(200, {0, 179.9});
        const auto all = candidates(*form, domain, true);
        EXPECT_EQ(all.size(), 43u * 43u * (form->uses_carry_in() ? 4u : 2u)) << name;
        for (const double target : {0.5, 2.0}) {
            double best = INFINITY;
            for (int w = ref::min_width; w <= ref::max_width; ++w)
                for (int c = ref::min_width; c <= ref::max_width; ++c)
                    for (const ref::Rounding r : {ref::Rounding::truncate, ref::Rounding::nearest})
                        for (const int cin : {0, 1}) {
                            ref::ArithConfig a;
                            a.width = w, a.cos_width = c, a.rounding = r, a.carry_in = cin;
                            const auto k = std::find_if(all.begin(), all.end(), [&](const Candidate& x) {
                                return x.arith.width == w && x.arith.cos_width == c && x.arith.rounding == r &&
                                       (!form->uses_carry_in() || x.arith.carry_in == cin);
                            });
                            ASSERT_NE(k, all.end()) << name << " W " << w << " C " << c;
                            const SetupUnitPrice unit = price_setup_unit(*form->setup_needs(a, domain));
                            ASSERT_GE(k->domain.setup_error_lsb, unit.error_lsb);  // the bound covers the unit
                            const auto b = form->error_bound(a, k->domain);
                            if (b && b->shade8() <= target)
                                best = std::min(best, cost_ge(form->cost(a, 200)) + unit.cost_ge);
                        }
            const auto chosen = cheapest_certified(all, {target, std::nullopt});
            ASSERT_TRUE(chosen.has_value()) << name;
            EXPECT_DOUBLE_EQ(chosen->total_cost_ge, best) << name << " target " << target;
            EXPECT_LE(chosen->bound->shade8(), target);
        }
    }
}

TEST(WidthChooser, AnAngleTargetIsMetToo) {
    const auto form = make_form("patent");
    const auto all = candidates(*form, exact_length(128, {0, 179.9}), true);
    const auto chosen = cheapest_certified(all, {255.0, 0.01});
    ASSERT_TRUE(chosen.has_value());
    EXPECT_LE(chosen->bound->degrees(), 0.01);
    const auto looser = cheapest_certified(all, {255.0, 0.1});
    EXPECT_LT(looser->total_cost_ge, chosen->total_cost_ge);
}

TEST(WidthChooser, UnbrokenIsTheFirstCandidateTheLinesDoNotBreak) {
    for (const char* name : {"patent", "reinsch", "lyon"}) {
        const auto form = make_form(name);
        WidthQuery q;
        q.form = form.get();
        q.domain = exact_length(48, {0, 30});
        q.target = {0.5, std::nullopt};
        q.search = fixed_lines();
        const auto answers = choose_widths(q);
        ASSERT_EQ(answers.size(), 2u);
        const WidthAnswer& unbroken = answers[1];
        ASSERT_EQ(unbroken.kind, "unbroken");

        const SearchTarget target = q.target.search_target();
        std::optional<Candidate> scanned;
        for (const Candidate& k : candidates(*form, q.domain, true)) {
            // The lines the chooser's full search of this candidate tries: its bound's peak, then the dense ones.
            SearchOptions own = q.search;
            own.psi = q.domain.psi;
            own.min_pixels = q.domain.min_pixels;
            if (k.bound && std::isfinite(k.bound->normal)) own.probes = {*k.bound};
            bool broken = false;
            for (const TestLine& line : search_lines(k.arith, q.domain.pixels, own))
                if ((broken = target.broken_by(measure_line(*form, k.arith, line)))) break;
            if (!broken) {
                scanned = k;
                break;
            }
        }
        ASSERT_EQ(unbroken.choice.has_value(), scanned.has_value()) << name;
        if (!scanned) continue;
        EXPECT_EQ(unbroken.choice->arith.width, scanned->arith.width) << name;
        EXPECT_EQ(unbroken.choice->arith.cos_width, scanned->arith.cos_width) << name;
        EXPECT_EQ(unbroken.choice->arith.rounding, scanned->arith.rounding) << name;
        EXPECT_EQ(unbroken.choice->arith.carry_in, scanned->arith.carry_in) << name;
        EXPECT_LE(unbroken.search.worst.shade8, 0.5);
        if (answers[0].choice) {
            EXPECT_LE(unbroken.choice->cost_ge, answers[0].choice->cost_ge);
        }
    }
}

TEST(WidthChooser, AFormWithoutABoundIsNotCertified) {
    const auto form = make_form("lyon");
    WidthQuery q;
    q.form = form.get();
    q.domain = exact_length(16, {0, 179.9});
    q.search = fixed_lines();
    const auto answers = choose_widths(q);
    EXPECT_FALSE(answers[0].choice.has_value());
    EXPECT_EQ(answers[0].note, "no proven bound for this form");
    // Lerp-based forms cannot follow slerp near 180 degrees at any width.
    EXPECT_FALSE(answers[1].choice.has_value());
    EXPECT_GT(answers[1].search.worst.shade8, 0.5);
}
}  // namespace

// When no width survives, the note says why: a form whose error is the same 8 bits narrower (lyon
// near 180 degrees, its own error against slerp) is not a width problem; a target below what
// 48 bits resolve is.
TEST(WidthChooser, TheNoteSaysWhenTheFormItselfBreaksEveryWidth) {
    const auto lyon = make_form("lyon");
    WidthQuery q;
    q.form = lyon.get();
    q.domain = exact_length(48, {0, 179.9});
    q.target = {0.5, std::nullopt};
    q.search = fixed_lines();
    const WidthAnswer own = choose_widths(q)[1];
    ASSERT_FALSE(own.choice.has_value());
    EXPECT_NE(own.note.find("broken by the form itself"), std::string::npos) << own.note;
    EXPECT_NE(own.note.find("not a width problem (narrow the spans' angle with --psi-max-deg)"), std::string::npos)
        << own.note;
    EXPECT_GT(own.search.worst.shade8, 100);

    const auto patent = make_form("patent");
    q.form = patent.get();
    q.target = {1e-9, std::nullopt};
    const WidthAnswer rounding = choose_widths(q)[1];
    ASSERT_FALSE(rounding.choice.has_value());
    EXPECT_EQ(rounding.note, "every configuration up to W=C=48 is broken; worst line shown for the richest one");
}
