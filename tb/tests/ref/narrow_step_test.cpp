// The sweep's 64-bit slice step equals the 128-bit reference step, field for field, wherever
// it is used (W + C <= 61), including the extreme codes and every overflow flag.
#include <gtest/gtest.h>

#include <random>

#include <normgen/ref/datapath.hpp>
#include "tests/ref/random_code.hpp"

using namespace normgen::ref;

using normgen::test::random_code;

TEST(NarrowStep, EqualsTheWideStepOnEveryWidthItCovers) {
    std::mt19937_64 rng(18419);
    long long steps = 0, overflows = 0;
    for (int w = min_width; w <= max_width; ++w)
        for (int c = min_width; c <= max_width && w + c <= 61; ++c)
            for (Rounding r : {Rounding::truncate, Rounding::nearest})
                for (int carry = 0; carry <= 1; ++carry) {
                    ArithConfig a{w, c, r, carry};
                    ASSERT_TRUE(narrow_step_exact(a));
                    for (int k = 0; k < 40; ++k) {
                        const code_t prev = random_code(rng, a.min_code(), a.max_code());
                        const code_t cur = random_code(rng, a.min_code(), a.max_code());
                        const code_t cos = random_code(rng, 0, a.cos_max_code());
                        const StepResult wide = slice_step(prev, cur, cos, a);
                        const StepResult narrow = slice_step_narrow(prev, cur, cos, a);
                        ASSERT_EQ(narrow.next, wide.next) << "W=" << w << " C=" << c;
                        ASSERT_EQ(narrow.product_overflow, wide.product_overflow) << "W=" << w << " C=" << c;
                        ASSERT_EQ(narrow.adder_overflow, wide.adder_overflow) << "W=" << w << " C=" << c;
                        ASSERT_EQ(narrow.result_overflow, wide.result_overflow) << "W=" << w << " C=" << c;
                        ++steps;
                        overflows += wide.result_overflow ? 1 : 0;
                    }
                }
    EXPECT_GT(steps, 50000);
    EXPECT_GT(overflows, 1000);  // the overflow paths were exercised, not only the quiet ones
}

TEST(NarrowStep, IsNotUsedWhereTheProductNeedsMoreThan64Bits) {
    EXPECT_TRUE(narrow_step_exact(ArithConfig{24, 37, Rounding::nearest, 1}));
    EXPECT_FALSE(narrow_step_exact(ArithConfig{24, 38, Rounding::nearest, 1}));
    EXPECT_FALSE(narrow_step_exact(ArithConfig{48, 48, Rounding::truncate, 0}));
}
