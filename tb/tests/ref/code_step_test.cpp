// The hot-path step (CodeStep, ReferenceDatapath::codes/clock) equals the block functions
// (slice_step) code for code on every width, 64-bit and 128-bit alike, and its wrap tracking
// agrees with slice_step's flags; output() still gives every flag.
#include <gtest/gtest.h>

#include <random>

#include <normgen/ref/reference_line.hpp>
#include "tests/ref/random_code.hpp"

using namespace normgen;
using namespace normgen::ref;

using normgen::test::random_code;

TEST(CodeStep, EqualsTheBlockFunctionsOnEveryWidth) {
    std::mt19937_64 rng(14);
    long long steps = 0, wide = 0, wraps = 0;
    for (int w = min_width; w <= max_width; ++w)
        for (int c = min_width; c <= max_width; ++c)
            for (Rounding r : {Rounding::truncate, Rounding::nearest})
                for (int carry = 0; carry <= 1; ++carry) {
                    const ArithConfig a{w, c, r, carry};
                    const CodeStep step(a);
                    ASSERT_EQ(step.narrow(), narrow_step_exact(a));
                    for (int k = 0; k < 12; ++k) {
                        const code_t prev = random_code(rng, a.min_code(), a.max_code());
                        const code_t cur = random_code(rng, a.min_code(), a.max_code());
                        const code_t cos = random_code(rng, 0, a.cos_max_code());
                        const StepResult ref = slice_step(prev, cur, cos, a);
                        ASSERT_EQ(step.next(prev, cur, cos), ref.next) << "W=" << w << " C=" << c;
                        ASSERT_EQ(step.next_wide(prev, cur, cos), ref.next) << "W=" << w << " C=" << c;
                        if (step.narrow()) {
                            ASSERT_EQ(step.next_narrow(prev, cur, cos), ref.next) << "W=" << w << " C=" << c;
                            bool wrapped = false;
                            ASSERT_EQ(step.next_narrow_wrapped(prev, cur, cos, wrapped), ref.next);
                            ASSERT_EQ(wrapped, ref.product_overflow || ref.adder_overflow) << "W=" << w << " C=" << c;
                        } else {
                            ++wide;
                        }
                        wraps += ref.product_overflow || ref.adder_overflow;
                        ++steps;
                    }
                }
    EXPECT_GT(steps, 80000);
    EXPECT_GT(wide, 20000);   // the 128-bit product path was exercised
    EXPECT_GT(wraps, 10000);  // and the wrapping inputs
}

// The datapath one step per clock against the old two-step loop of slice_step, on real lines,
// for every configuration kind: narrow and wide products, both roundings and carries.
TEST(CodeStep, DatapathEqualsTheSliceStepLoopOnLines) {
    std::mt19937_64 rng(18419);
    std::uniform_real_distribution<double> u(-1, 1);
    for (const auto& [w, c] : {std::pair{8, 8}, std::pair{16, 16}, std::pair{24, 24}, std::pair{24, 37},
                               std::pair{24, 38}, std::pair{32, 32}, std::pair{48, 48}, std::pair{12, 6}})
        for (const char* preset : {"corrected", "patent"})
            for (Rounding r : {Rounding::truncate, Rounding::nearest}) {
                DeviceConfig config = DeviceConfig::preset(preset);
                config.arith.width = w;
                config.arith.cos_width = c;
                config.arith.rounding = r;
                for (int line = 0; line < 6; ++line) {
                    const Vec3 na{u(rng), u(rng), u(rng) + 1.5}, nb{u(rng), u(rng), u(rng)};
                    const long long pixels = 3 + static_cast<long long>(rng() % 700);
                    const LineSetup s = setup_line(na, nb, pixels, config);
                    ReferenceDatapath fast(s, config.arith), tracked(s, config.arith, true);
                    std::array<code_t, 3> prev = s.n0, cur = s.n1;
                    // Past the line's end too (the literal counter strobes n-1 and beyond): wraps.
                    for (long long t = 2; t < pixels + 200; ++t) {
                        std::array<code_t, 3> next{};
                        bool any = false;
                        for (int i = 0; i < 3; ++i) {
                            const StepResult sr = slice_step(prev[i], cur[i], s.cos_code, config.arith);
                            next[i] = sr.next;
                            any |= sr.product_overflow || sr.adder_overflow;
                        }
                        ASSERT_EQ(fast.t(), t);
                        ASSERT_EQ(fast.codes(), next) << "W=" << w << " C=" << c << " t=" << t;
                        ASSERT_EQ(tracked.codes(), next) << "W=" << w << " C=" << c << " t=" << t;
                        ASSERT_EQ(tracked.wrapped(), any) << "W=" << w << " C=" << c << " t=" << t;
                        const ReferenceNormal o = fast.output();
                        ASSERT_EQ(o.t, t);
                        ASSERT_EQ(o.code, next);
                        fast.clock();
                        tracked.clock();
                        prev = cur;
                        cur = next;
                    }
                }
            }
}

// reference_line keeps its flags: the normals and flags of the block functions.
TEST(CodeStep, ReferenceLineKeepsEveryFlag) {
    DeviceConfig config = DeviceConfig::preset("corrected");
    config.arith.width = 10;
    config.arith.cos_width = 10;
    LineSetup s = setup_line({1, 0, 0}, {-0.6, 0.8, 0}, 400, config);
    s.n1[0] = config.arith.max_code();  // a loaded N(1) far off the circle: the blocks wrap
    s.n0[1] = config.arith.min_code();
    std::array<code_t, 3> prev = s.n0, cur = s.n1;
    long long flagged = 0;
    for (const ReferenceNormal& n : reference_line(s, config.arith, 600)) {
        for (int i = 0; i < 3; ++i) {
            const StepResult sr = slice_step(prev[i], cur[i], s.cos_code, config.arith);
            ASSERT_EQ(n.code[i], sr.next);
            ASSERT_EQ(n.overflow[i].product, sr.product_overflow);
            ASSERT_EQ(n.overflow[i].adder, sr.adder_overflow);
            ASSERT_EQ(n.overflow[i].result, sr.result_overflow);
            flagged += sr.product_overflow || sr.adder_overflow;
            prev[i] = cur[i];
            cur[i] = sr.next;
        }
    }
    EXPECT_GT(flagged, 0);
}

// run(count, consume): the same codes and state as count rounds of codes() and clock(), in pieces.
TEST(CodeStep, RunEqualsCodesAndClock) {
    for (const auto& [w, c] : {std::pair{24, 24}, std::pair{16, 12}, std::pair{40, 30}})
        for (bool track : {false, true}) {
            DeviceConfig config = DeviceConfig::preset("corrected");
            config.arith.width = w;
            config.arith.cos_width = c;
            const LineSetup s = setup_line({0, 0.6, 0.8}, {0.36, 0.48, -0.8}, 1000, config);
            ReferenceDatapath stepped(s, config.arith, track), batched(s, config.arith, track);
            std::vector<std::array<code_t, 3>> by_step, by_run;
            for (int k = 0; k < 998; ++k) {
                by_step.push_back(stepped.codes());
                stepped.clock();
            }
            for (long long piece : {0LL, 1LL, 300LL, 2LL, 695LL}) {
                batched.run(piece, [&](const std::array<code_t, 3>& codes) { by_run.push_back(codes); });
                ASSERT_EQ(batched.t(), 2 + static_cast<long long>(by_run.size()));
            }
            EXPECT_EQ(by_run, by_step) << "W=" << w << " C=" << c;
            EXPECT_EQ(batched.codes(), stepped.codes());
            EXPECT_EQ(batched.output().code, stepped.output().code);
        }
}
