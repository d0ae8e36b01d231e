#pragma once
// The linear interpolation the prior art starts from (Lyon 1993, Deering et al. 1988): per
// component an accumulator stepped by (N_B - N_A)/(n-1). Accumulator and step carry
// G = ceil(log2(n-1)) + 1 guard bits below the W-bit output, so the accumulated step rounding
// stays under 1/4 LSB of W over the line: the prior-art models are not handicapped by a
// cheap interpolator.
#include <array>

#include <normgen/ref/fixed_point.hpp>
#include <normgen/ref/line_setup.hpp>

namespace normgen::explore {

int interpolator_guard_bits(long long pixels);

class LinearInterpolator {
public:
    LinearInterpolator(const ref::LineSetup& line, const ref::ArithConfig& arith);
    // The W-bit code (frac W-2) of the current point, cut from the accumulator by the rounding
    // mode; `overflow` is set if it does not fit W bits.
    std::array<ref::code_t, 3> output(bool& overflow) const;
    void advance();

    static long long register_bits(const ref::ArithConfig& arith, long long pixels);  // accumulators + steps

private:
    ref::ArithConfig arith_;
    int guard_bits_;
    std::array<ref::wide_t, 3> accumulator_{}, step_{};
};

}  // namespace normgen::explore
