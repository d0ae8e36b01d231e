// price_setup_unit: the guard bits meet the requested error with the proven bound, the faithful
// unit is cheaper, clocks and replication follow the line length, k's domain is honoured.
#include <gtest/gtest.h>

#include <cmath>

#include <normgen/ref/setup_unit_bound.hpp>
#include <normgen/explore/setup_unit_cost.hpp>

using namespace normgen;
using namespace normgen::explore;

namespace {
SetupNeeds needs(int w, int c, long long pixels, double error_lsb = 0.5) {
    SetupNeeds n;
    n.state_bits = w;
    n.coef_bits = c;
    n.pixels = pixels;
    n.error_lsb = error_lsb;
    return n;
}
}  // namespace

TEST(SetupPrice, CorrectlyRoundedAsksForOneThirtySecondBeyond) {
    for (int w : {12, 16, 20, 28}) {
        const SetupUnitPrice p = price_setup_unit(needs(w, w, 1024));
        EXPECT_GT(p.error_lsb, 0.5);
        EXPECT_LE(p.error_lsb, 0.5 + 1.0 / 32);
        EXPECT_EQ(p.guard_bits, ref::setup_guard_bits(w, w, 10, ref::default_psi_max_rad, 1.0 / 32));
        const ref::SetupUnitWidths widths = ref::setup_unit_widths(std::max(w - 2, w - 1), p.guard_bits, 10);
        EXPECT_DOUBLE_EQ(p.error_lsb, 0.5 + ref::setup_unit_excess_lsb(widths, w, w, ref::default_psi_max_rad));
        EXPECT_EQ(p.frac_bits, widths.frac_bits);
        EXPECT_GT(p.cost_ge, 0);
    }
}

TEST(SetupPrice, FaithfulIsCheaperAndWithinItsRequest) {
    const SetupUnitPrice rounded = price_setup_unit(needs(20, 24, 1024)),
                         faithful = price_setup_unit(needs(20, 24, 1024, 1.0));
    EXPECT_LE(faithful.error_lsb, 1.0);
    EXPECT_LT(faithful.guard_bits, rounded.guard_bits);
    EXPECT_LT(faithful.cost_ge, rounded.cost_ge);
    EXPECT_LT(faithful.clocks, rounded.clocks);
}

TEST(SetupPrice, CostGrowsWithWidthAndReplicatesForShortLines) {
    EXPECT_LT(price_setup_unit(needs(16, 16, 4096)).cost_ge, price_setup_unit(needs(28, 28, 4096)).cost_ge);
    const SetupUnitPrice long_lines = price_setup_unit(needs(16, 16, 4096)),
                         short_lines = price_setup_unit(needs(16, 16, 64));
    EXPECT_EQ(long_lines.units, 1);
    EXPECT_GT(short_lines.units, 1);
    EXPECT_EQ(short_lines.units, (short_lines.clocks + 63) / 64);
    // Restart's reloads: two exact normals a segment cost clocks.
    SetupNeeds restart = needs(19, 6, 1024);
    restart.normals_per_line = 2 * (1024 / 16);
    const SetupUnitPrice reloads = price_setup_unit(restart);
    EXPECT_GT(reloads.reload_clocks, 0);
    EXPECT_GT(reloads.reload_engines, 0);
    SetupNeeds once = restart;
    once.normals_per_line = 2;
    EXPECT_GT(reloads.cost_ge, price_setup_unit(once).cost_ge);
    EXPECT_EQ(reloads.clocks, price_setup_unit(once).clocks);
}

TEST(SetupPrice, TheCoefficientKHasAStatedDomain) {
    SetupNeeds k = needs(20, 11, 1024);
    k.coef_is_k = true;
    k.coef_exp_bits = 7;
    const SetupUnitPrice loose = price_setup_unit(k);
    EXPECT_GT(loose.k_phi_min_rad, 0);
    k.k_phi_min_rad = loose.k_phi_min_rad / 1000;
    const SetupUnitPrice tight = price_setup_unit(k);
    EXPECT_LE(tight.k_phi_min_rad, k.k_phi_min_rad);
    EXPECT_GT(tight.guard_bits, loose.guard_bits);
}

// Near 180 degrees at W = 44 the double inputs' own error is the floor: the price says so
// through error_lsb rather than promising the request.
TEST(SetupPrice, AnUnreachableRequestReturnsTheProvenFloor) {
    const SetupUnitPrice p = price_setup_unit(needs(44, 44, 4096));
    EXPECT_GT(p.error_lsb, 0.5 + 1.0 / 32);
    EXPECT_DOUBLE_EQ(p.error_lsb, 0.5 + ref::setup_unit_excess_lsb(ref::setup_unit_widths(43, p.guard_bits, 12), 44, 44,
                                                                   ref::default_psi_max_rad));
    SetupNeeds narrow = needs(44, 44, 4096);
    narrow.psi_max_rad = 1.5;  // away from antiparallel it is reachable
    EXPECT_LE(price_setup_unit(narrow).error_lsb, 0.5 + 1.0 / 32);
}

TEST(SetupPrice, BadNeedsAreRefused) {
    EXPECT_THROW(price_setup_unit(needs(0, 16, 64)), std::invalid_argument);
    EXPECT_THROW(price_setup_unit(needs(16, 16, 64, 0.4)), std::invalid_argument);
}
