#include <normgen/explore/linear_interpolator.hpp>

#include <cmath>

#include <normgen/explore/fixed_cut.hpp>

namespace normgen::explore {

namespace {
// Up to W - 2 + G = 67 fraction bits: past a long long, so round in long double and convert.
ref::wide_t nearest_code(long double value, int frac_bits) {
    return static_cast<ref::wide_t>(std::round(std::ldexp(value, frac_bits)));
}
}  // namespace

int interpolator_guard_bits(long long pixels) {
    int bits = 0;
    while ((1LL << bits) < pixels - 1) ++bits;
    return bits + 1;
}

LinearInterpolator::LinearInterpolator(const ref::LineSetup& line, const ref::ArithConfig& arith)
    : arith_(arith), guard_bits_(interpolator_guard_bits(line.pixels)) {
    const int frac = arith.frac_bits() + guard_bits_;
    const long double steps = static_cast<long double>(line.pixels - 1);
    for (int i = 0; i < 3; ++i) {
        const long double a = ref::component(line.na, i), b = ref::component(line.nb, i);
        accumulator_[i] = nearest_code(a, frac);
        step_[i] = nearest_code((b - a) / steps, frac);
    }
}

std::array<ref::code_t, 3> LinearInterpolator::output(bool& overflow) const {
    std::array<ref::code_t, 3> code{};
    for (int i = 0; i < 3; ++i) {
        const ref::wide_t cut = cut_low_bits(accumulator_[i], guard_bits_, arith_.rounding);
        overflow |= !ref::fits_signed(cut, arith_.width);
        code[i] = ref::wrap_signed(cut, arith_.width);
    }
    return code;
}

void LinearInterpolator::advance() {
    for (int i = 0; i < 3; ++i) accumulator_[i] += step_[i];
}

long long LinearInterpolator::register_bits(const ref::ArithConfig& arith, long long pixels) {
    return 6LL * (arith.width + interpolator_guard_bits(pixels));
}

}  // namespace normgen::explore
