#include <normgen/explore/lyon_form.hpp>

#include <normgen/explore/depth_model.hpp>
#include <normgen/explore/fixed_cut.hpp>
#include <normgen/explore/linear_interpolator.hpp>

namespace normgen::explore {

ref::wide_t squared_length(const std::array<ref::code_t, 3>& n, const ref::ArithConfig& arith) {
    ref::wide_t sum = 0;
    for (const ref::code_t c : n) sum += cut_low_bits(ref::wide_t{c} * c, arith.frac_bits(), arith.rounding);
    return sum;
}

std::array<ref::code_t, 3> lyon_normalise(const std::array<ref::code_t, 3>& n, const ref::ArithConfig& arith,
                                          bool& overflow) {
    const int f = arith.frac_bits();
    // (3 - N.N) / 2: the halving is a wiring shift, so the factor has frac f + 1.
    const ref::wide_t factor = (ref::wide_t{3} << f) - squared_length(n, arith);
    std::array<ref::code_t, 3> out{};
    for (int i = 0; i < 3; ++i) {
        const ref::wide_t scaled = cut_low_bits(factor * n[i], f + 1, arith.rounding);
        overflow |= !ref::fits_signed(scaled, arith.width);
        out[i] = ref::wrap_signed(scaled, arith.width);
    }
    return out;
}

Cost LyonForm::cost(const ref::ArithConfig& arith, long long pixels) const {
    Cost c;
    c.multipliers = 6;  // three squares, three scalings
    c.adders = 6;       // three interpolation steps, two for the dot product, one for 3 - N.N
    c.multiplier_cells = 6LL * arith.width * arith.width;
    c.adder_bits = 3LL * (arith.width + interpolator_guard_bits(pixels)) + 3LL * arith.width;
    c.register_bits = LinearInterpolator::register_bits(arith, pixels);
    c.pipeline_stages = 5;  // square, add, add, subtract, scale
    c.setup_normals = 2;    // N_A, N_B
    c.depth_levels = multiply_add_levels(arith.width, arith.width);  // pipelined: a square or a scaling a stage
    return c;
}

void LyonForm::run(const LineInput& line, const ref::ArithConfig& arith, LineMetrics& metrics) const {
    LinearInterpolator lerp(line.setup, arith);
    for (long long t = 0; t < line.setup.pixels; ++t, lerp.advance()) {
        bool overflow = false;
        const std::array<ref::code_t, 3> n = lerp.output(overflow);
        metrics.add(t, lyon_normalise(n, arith, overflow), overflow);
    }
}

}  // namespace normgen::explore
