// Golden values for every arithmetic primitive of model/ref/datapath.hpp and fixed_point.hpp at
// the edges of its domain: W and C at both ends (6 and 48, and mixed), both roundings, both
// carry-ins, the codes at and next to the ends of their ranges. The expectations come from an
// oracle written here from the definitions of docs/number-formats.md in plain __int128 integer
// arithmetic (floor division by a power of two as a quotient and a remainder, wrapping as a
// residue modulo 2^W, ~a as -a - 1), not from datapath.hpp; and a few values worked by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <normgen/ref/datapath.hpp>

using namespace normgen::ref;

namespace {

using i128 = wide_t;  // __int128 (fixed_point.hpp)

i128 pow2(int k) { return i128{1} << k; }

// floor(a / 2^k), from C++'s truncating quotient and its remainder.
i128 floor_div(i128 a, int k) {
    const i128 d = pow2(k);
    i128 q = a / d;
    if (a % d != 0 && a < 0) q -= 1;
    return q;
}

// The residue of v modulo 2^w in [-2^(w-1), 2^(w-1)).
i128 wrap(i128 v, int w) {
    const i128 m = pow2(w);
    i128 r = v % m;
    if (r < 0) r += m;
    return r >= pow2(w - 1) ? r - m : r;
}

bool fits(i128 v, int w) { return v >= -pow2(w - 1) && v < pow2(w - 1); }

struct Oracle {
    int w, c;
    bool nearest;
    int cin;
    // Multiplier 2/6/10 before its W-bit cut wraps: cos x 2N, C - 1 fraction bits cut, half an
    // LSB added first for nearest (round half up).
    i128 product_unwrapped(i128 cos_code, i128 n) const {
        const i128 full = cos_code * (2 * n);
        return nearest ? floor_div(full + pow2(c - 2), c - 1) : floor_div(full, c - 1);
    }
    // Adder 1/5/9: ~N(t-1) + P + cin with ~a = -a - 1, before the W-bit wrap.
    i128 sum_unwrapped(i128 prev, i128 product_code) const { return (-prev - 1) + product_code + cin; }
};

std::vector<i128> normal_edges(int w) {
    const i128 lo = -pow2(w - 1), hi = pow2(w - 1) - 1;
    return {lo, lo + 1, -pow2(w - 2), -1, 0, 1, pow2(w - 2), hi - 1, hi};
}

std::vector<i128> cos_edges(int c) {
    return {0, 1, pow2(c - 2), pow2(c - 1) - 1, pow2(c - 1), pow2(c - 1) + 1, pow2(c) - 2, pow2(c) - 1};
}

struct Case {
    int w, c;
};
const Case widths[] = {{6, 6}, {6, 48}, {48, 6}, {48, 48}, {24, 24}, {7, 9}};

ArithConfig config(int w, int c, bool nearest, int cin) {
    ArithConfig a;
    a.width = w;
    a.cos_width = c;
    a.rounding = nearest ? Rounding::nearest : Rounding::truncate;
    a.carry_in = cin;
    return a;
}

std::string name(int w, int c, bool nearest, int cin) {
    return "W=" + std::to_string(w) + " C=" + std::to_string(c) + (nearest ? " nearest" : " truncate") +
           " cin=" + std::to_string(cin);
}

}  // namespace

TEST(DatapathGolden, WrapFitsAndRawCodesAtEveryWidthEdge) {
    for (int w : {6, 7, 24, 47, 48}) {
        for (i128 v : {-pow2(w) - 1, -pow2(w - 1) - 1, -pow2(w - 1), i128{-1}, i128{0}, pow2(w - 1) - 1, pow2(w - 1),
                       pow2(w), pow2(w) + 5, pow2(90) + 3}) {
            EXPECT_EQ(wrap_signed(v, w), static_cast<code_t>(wrap(v, w))) << "w=" << w;
            EXPECT_EQ(fits_signed(v, w), fits(v, w)) << "w=" << w;
        }
        for (i128 n : normal_edges(w)) {
            const auto code = static_cast<code_t>(n);
            const i128 raw = n < 0 ? n + pow2(w) : n;  // the W-bit pattern
            EXPECT_EQ(to_raw(code, w), static_cast<std::uint64_t>(raw)) << "w=" << w;
            EXPECT_EQ(from_raw(static_cast<std::uint64_t>(raw), w), code) << "w=" << w;
            EXPECT_EQ(inverted_output(code, w), static_cast<code_t>(-n - 1)) << "w=" << w;  // ~a, in range
        }
    }
}

TEST(DatapathGolden, MultiplierAdderAndStepAtTheEdges) {
    long long checked = 0;
    for (const Case& k : widths)
        for (bool nearest : {false, true})
            for (int cin : {0, 1}) {
                const Oracle o{k.w, k.c, nearest, cin};
                const ArithConfig a = config(k.w, k.c, nearest, cin);
                const CodeStep step(a);
                const std::string where = name(k.w, k.c, nearest, cin);
                for (i128 cos_code : cos_edges(k.c))
                    for (i128 cur : normal_edges(k.w)) {
                        const i128 p = o.product_unwrapped(cos_code, cur);
                        const BlockResult m =
                            multiplier_product(static_cast<code_t>(cos_code), static_cast<code_t>(cur), a);
                        ASSERT_EQ(m.code, static_cast<code_t>(wrap(p, k.w))) << where;
                        ASSERT_EQ(m.overflow, !fits(p, k.w)) << where;
                        for (i128 prev : normal_edges(k.w)) {
                            const i128 s = o.sum_unwrapped(prev, wrap(p, k.w));
                            const BlockResult add =
                                adder_sum(inverted_output(static_cast<code_t>(prev), k.w), m.code, cin, k.w);
                            ASSERT_EQ(add.code, static_cast<code_t>(wrap(s, k.w))) << where;
                            ASSERT_EQ(add.overflow, !fits(s, k.w)) << where;
                            // The step, and whether N(t+1) differs from an unbounded datapath.
                            const i128 exact = p - prev - 1 + cin;
                            const auto pc = static_cast<code_t>(prev), cc = static_cast<code_t>(cur);
                            const auto xc = static_cast<code_t>(cos_code);
                            const StepResult r = slice_step(pc, cc, xc, a);
                            ASSERT_EQ(r.next, static_cast<code_t>(wrap(s, k.w))) << where;
                            ASSERT_EQ(r.product_overflow, !fits(p, k.w)) << where;
                            ASSERT_EQ(r.adder_overflow, !fits(s, k.w)) << where;
                            ASSERT_EQ(r.result_overflow, !fits(exact, k.w)) << where;
                            ASSERT_EQ(static_cast<code_t>(wrap(exact, k.w)), r.next) << where;  // the wraps agree
                            ASSERT_EQ(step.next(pc, cc, xc), r.next) << where;
                            ASSERT_EQ(step.next_wide(pc, cc, xc), r.next) << where;
                            if (narrow_step_exact(a)) {
                                const StepResult n = slice_step_narrow(pc, cc, xc, a);
                                ASSERT_EQ(n.next, r.next) << where;
                                ASSERT_EQ(n.product_overflow, r.product_overflow) << where;
                                ASSERT_EQ(n.adder_overflow, r.adder_overflow) << where;
                                ASSERT_EQ(n.result_overflow, r.result_overflow) << where;
                                ASSERT_EQ(step.next_narrow(pc, cc, xc), r.next) << where;
                                bool wrapped = false;
                                ASSERT_EQ(step.next_narrow_wrapped(pc, cc, xc, wrapped), r.next) << where;
                                ASSERT_EQ(wrapped, !fits(p, k.w) || !fits(s, k.w)) << where;
                            }
                            ++checked;
                        }
                    }
            }
    EXPECT_EQ(checked, 6LL * 2 * 2 * 8 * 9 * 9);
}

// Worked by hand (W = C = 6: LSB 1/16, cos LSB 1/32; W = C = 48).
TEST(DatapathGolden, HandWorkedValues) {
    const ArithConfig t6 = config(6, 6, false, 1), n6 = config(6, 6, true, 1);
    // N = -1 LSB, cos = 1 LSB: 1 * -2 = -2, / 32 = -0.0625: floor -1; nearest (-2 + 16) / 32 -> 0.
    EXPECT_EQ(multiplier_product(1, -1, t6).code, -1);
    EXPECT_EQ(multiplier_product(1, -1, n6).code, 0);
    // N = 31 (1.9375), cos = 63 (1.96875): 63 * 62 = 3906, / 32 = 122.06 -> 122 = 64 + 58 -> 58 - 64 = -6, wrapped.
    EXPECT_EQ(multiplier_product(63, 31, t6).code, -6);
    EXPECT_TRUE(multiplier_product(63, 31, t6).overflow);
    EXPECT_EQ(multiplier_product(63, 31, n6).code, -6);  // (3906 + 16) / 32 = 122.56 -> 122
    // N = -32 (-2.0), cos = 63: -4032 / 32 = -126 exactly = -128 + 2 -> 2, wrapped.
    EXPECT_EQ(multiplier_product(63, -32, t6).code, 2);
    // N = 3 (0.1875), cos = 17 (0.53125): 17 * 6 = 102, / 32 = 3.19: floor 3; nearest 118 / 32 -> 3.
    EXPECT_EQ(multiplier_product(17, 3, t6).code, 3);
    EXPECT_EQ(multiplier_product(17, 5, n6).code, 5);  // 170 / 32 = 5.31; 186 / 32 = 5.81 -> 5
    EXPECT_EQ(multiplier_product(19, 5, n6).code, 6);  // 190 / 32 = 5.94 floor 5; 206 / 32 = 6.44 -> 6
    EXPECT_EQ(multiplier_product(19, 5, t6).code, 5);
    // Adder, carry-in 0 and 1: ~5 + 9 + cin = -6 + 9 + cin.
    EXPECT_EQ(adder_sum(inverted_output(5, 6), 9, 0, 6).code, 3);
    EXPECT_EQ(adder_sum(inverted_output(5, 6), 9, 1, 6).code, 4);
    // ~(-32) = 31; 31 + 31 + 1 = 63 -> -1, wrapped.
    EXPECT_EQ(adder_sum(inverted_output(-32, 6), 31, 1, 6).code, -1);
    EXPECT_TRUE(adder_sum(inverted_output(-32, 6), 31, 1, 6).overflow);
    // W = C = 48: N = 1 LSB, cos = 1.0 (2^47): 2^47 * 2 / 2^47 = 2. N = max, cos = max:
    // (2^48 - 1)(2^48 - 2) / 2^47 = 2^49 - 6 + 2^-46 -> floor 2^49 - 6 -> -6 after the 48-bit wrap.
    const ArithConfig t48 = config(48, 48, false, 1), n48 = config(48, 48, true, 1);
    EXPECT_EQ(multiplier_product(code_t{1} << 47, 1, t48).code, 2);
    const code_t max48 = (code_t{1} << 47) - 1, cos_max48 = (code_t{1} << 48) - 1;
    EXPECT_EQ(multiplier_product(cos_max48, max48, t48).code, -6);
    EXPECT_EQ(multiplier_product(cos_max48, max48, n48).code, -6);
    // The worked example of docs/number-formats.md (W = C = 16, truncate, carry-in 1).
    const ArithConfig t16 = config(16, 16, false, 1);
    EXPECT_EQ(multiplier_product(31946, 3646, t16).code, 7109);
    EXPECT_EQ(slice_step(0, 3646, 31946, t16).next, 7109);
    EXPECT_EQ(slice_step(16384, 15973, 31946, t16).next, 14760);
}

// quantize: the nearest code, ties away from zero, saturated to the format.
TEST(DatapathGolden, QuantizeAtTheEdges) {
    for (int w : {6, 48}) {
        const int f = w - 2;
        const code_t lo = -(code_t{1} << (w - 1)), hi = (code_t{1} << (w - 1)) - 1;
        const double lsb = std::ldexp(1.0, -f);
        EXPECT_EQ(quantize(1.0, f, lo, hi), code_t{1} << f);
        EXPECT_EQ(quantize(-2.0, f, lo, hi), lo);
        EXPECT_EQ(quantize(2.0, f, lo, hi), hi);  // saturates
        EXPECT_EQ(quantize(-3.0, f, lo, hi), lo);
        EXPECT_EQ(quantize(0.5 * lsb, f, lo, hi), 1);  // tie: away from zero
        EXPECT_EQ(quantize(-0.5 * lsb, f, lo, hi), -1);
        EXPECT_EQ(quantize(2.5 * lsb, f, lo, hi), 3);
        EXPECT_EQ(quantize(0.49 * lsb, f, lo, hi), 0);
        EXPECT_EQ(quantize(1.51 * lsb, f, lo, hi), 2);
        EXPECT_EQ(quantize(-1.49 * lsb, f, lo, hi), -1);
        EXPECT_EQ(quantize(static_cast<double>(hi) * lsb, f, lo, hi), hi);
    }
}
