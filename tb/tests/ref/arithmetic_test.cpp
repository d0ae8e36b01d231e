// Block arithmetic of adders 1/5/9 and multipliers 2/6/10 on hand-computable cases.
#include <gtest/gtest.h>

#include <random>

#include <normgen/ref/datapath.hpp>

using namespace normgen::ref;

namespace {
ArithConfig config(int w, int c, Rounding r, int cin) {
    ArithConfig a;
    a.width = w;
    a.cos_width = c;
    a.rounding = r;
    a.carry_in = cin;
    return a;
}
}  // namespace

TEST(Adder, CarryInZeroGivesAMinusBMinusOne) {
    std::mt19937_64 rng(1);
    for (int width : {6, 16, 33, 48}) {
        const code_t lo = -(code_t{1} << (width - 2)), hi = (code_t{1} << (width - 2)) - 1;
        std::uniform_int_distribution<code_t> dist(lo, hi);
        for (int k = 0; k < 2000; ++k) {
            const code_t a = dist(rng), b = dist(rng);
            const BlockResult r = adder_sum(inverted_output(b, width), a, 0, width);
            EXPECT_EQ(r.code, a - b - 1) << "width " << width;
            EXPECT_FALSE(r.overflow);
            EXPECT_EQ(adder_sum(inverted_output(b, width), a, 1, width).code, a - b);
        }
    }
}

TEST(Adder, WrapsAndFlagsOverflow) {
    // W = 8: range [-128, 127]. 100 - (-100) = 200 wraps to -56.
    const BlockResult r = adder_sum(inverted_output(-100, 8), 100, 1, 8);
    EXPECT_TRUE(r.overflow);
    EXPECT_EQ(r.code, 200 - 256);
}

TEST(Multiplier, TruncateFloorsAndNearestRoundsHalfUp) {
    // W = 8 (6 fraction bits), C = 8 (7 fraction bits).
    const ArithConfig t = config(8, 8, Rounding::truncate, 1), n = config(8, 8, Rounding::nearest, 1);
    EXPECT_EQ(multiplier_product(64, 48, t).code, 48);   // 2 * 0.5 * 0.75 = 0.75 exactly
    EXPECT_EQ(multiplier_product(65, 1, t).code, 1);     // 130 / 128 = 1.016 -> 1
    EXPECT_EQ(multiplier_product(65, -1, t).code, -2);   // -1.016 floors to -2
    EXPECT_EQ(multiplier_product(65, -1, n).code, -1);   // nearest: -1
    EXPECT_EQ(multiplier_product(96, 1, t).code, 1);     // 192 / 128 = 1.5 -> 1
    EXPECT_EQ(multiplier_product(96, 1, n).code, 2);     // half rounds up
    EXPECT_EQ(multiplier_product(96, -1, n).code, -1);   // -1.5 rounds up to -1
}

TEST(Multiplier, ProductWrapIsFlaggedAndUndoneByTheAdder) {
    // cos = 1, N(t) = N(t-1) = 1.0: 2 cos N = 2.0 does not fit [-2, 2) but N(t+1) = 1.0 does.
    const ArithConfig a = config(8, 8, Rounding::truncate, 1);
    const StepResult r = slice_step(64, 64, 128, a);
    EXPECT_TRUE(r.product_overflow);
    EXPECT_TRUE(r.adder_overflow);
    EXPECT_FALSE(r.result_overflow);
    EXPECT_EQ(r.next, 64);
}

TEST(Multiplier, ResultOverflowIsFlagged) {
    // N(t) = 1.0, N(t-1) = -1.0, cos = 1: N(t+1) = 3.0 cannot be held in [-2, 2).
    const ArithConfig a = config(8, 8, Rounding::truncate, 1);
    const StepResult r = slice_step(-64, 64, 128, a);
    EXPECT_TRUE(r.result_overflow);
    EXPECT_EQ(r.next, wrap_signed(192, 8));
}

TEST(Multiplier, WidestFormatsAreExact) {
    // 48-bit register times 48-bit cos: the 97-bit product must not lose a bit.
    const ArithConfig a = config(48, 48, Rounding::truncate, 1);
    const code_t n = (code_t{1} << 46) - 3;          // just under 1.0
    const code_t c = (code_t{1} << 47) - 1;          // just under 1.0
    const wide_t exact = (static_cast<wide_t>(c) * (2 * static_cast<wide_t>(n))) >> 47;
    const BlockResult r = multiplier_product(c, n, a);
    EXPECT_EQ(r.code, static_cast<code_t>(exact));
    EXPECT_FALSE(r.overflow);
}

TEST(FixedPoint, RawCodesRoundTrip) {
    for (int w : {6, 17, 48})
        for (code_t c : {code_t{0}, code_t{1}, code_t{-1}, -(code_t{1} << (w - 1)), (code_t{1} << (w - 1)) - 1})
            EXPECT_EQ(from_raw(to_raw(c, w), w), c);
    EXPECT_EQ(to_raw(-1, 8), 0xFFu);
}
