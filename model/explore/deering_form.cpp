#include <normgen/explore/deering_form.hpp>

#include <cmath>

#include <normgen/explore/depth_model.hpp>
#include <normgen/explore/fixed_cut.hpp>
#include <normgen/explore/linear_interpolator.hpp>
#include <normgen/explore/lyon_form.hpp>

namespace normgen::explore {

namespace {
// N.N of W <= 48-bit codes is below 2^50, so it fits the 64-bit count-leading-zeros.
int highest_bit(ref::wide_t positive) { return 63 - __builtin_clzll(static_cast<unsigned long long>(positive)); }
}  // namespace

DeeringForm::DeeringForm(int table_size) : table_size_(table_size), index_bits_(0) {
    while ((2 << index_bits_) < table_size_) ++index_bits_;
}

const std::vector<ref::code_t>& DeeringForm::table(int cos_width) const {
    std::call_once(built_[cos_width], [&] {
        const int half = table_size_ / 2;
        std::vector<ref::code_t>& entries = tables_[cos_width];
        entries.reserve(table_size_);
        for (int octave = 0; octave < 2; ++octave) {
            const double base = 0.25 * (1 << octave), cell = base / half;
            for (int i = 0; i < half; ++i) {
                const double mid = base + (i + 0.5) * cell;
                entries.push_back(
                    ref::quantize(1.0 / std::sqrt(mid), cos_width - 1, 0, (ref::code_t{1} << cos_width) - 1));
            }
        }
    });
    return tables_[cos_width];
}

Cost DeeringForm::cost(const ref::ArithConfig& arith, long long pixels) const {
    Cost c;
    c.multipliers = 6;  // three squares, three scalings
    c.adders = 5;       // three interpolation steps, two for the dot product
    c.multiplier_cells = 3LL * arith.width * arith.width + 3LL * arith.width * arith.cos_width;
    c.adder_bits = 3LL * (arith.width + interpolator_guard_bits(pixels)) + 2LL * arith.width;
    c.register_bits = LinearInterpolator::register_bits(arith, pixels);
    c.table_bits = static_cast<long long>(table_size_) * arith.cos_width;
    c.pipeline_stages = 5;  // square, add, add, table look-up, scale
    c.setup_normals = 2;
    c.depth_levels = multiply_add_levels(arith.width, std::max(arith.width, arith.cos_width));  // pipelined, as lyon
    return c;
}

std::array<ref::code_t, 3> DeeringForm::normalise(const std::array<ref::code_t, 3>& n, const ref::ArithConfig& arith,
                                                  bool& overflow) const {
    const ref::wide_t s = squared_length(n, arith);
    if (s <= 0) return n;  // a zero vector has no direction; pass it on
    const int f = arith.frac_bits();
    // N.N = s 2^-f in [2^(p-f), 2^(p-f+1)); q even: mantissa in [1/4, 1/2), else [1/2, 1).
    const int p = highest_bit(s);
    const int q = p - f + 2;
    const int octave = q & 1;
    const int exponent = (q - octave) / 2;  // N.N = m 4^exponent
    const int below = p - index_bits_;
    const ref::wide_t index_mask = (ref::wide_t{1} << index_bits_) - 1;
    const ref::wide_t index = (below >= 0 ? s >> below : s << -below) & index_mask;
    const ref::code_t entry = table(arith.cos_width)[static_cast<std::size_t>(octave * (table_size_ / 2) + index)];
    std::array<ref::code_t, 3> out{};
    for (int i = 0; i < 3; ++i) {
        const ref::wide_t scaled =
            cut_low_bits(ref::wide_t{n[i]} * entry, arith.cos_frac_bits() + exponent, arith.rounding);
        overflow |= !ref::fits_signed(scaled, arith.width);
        out[i] = ref::wrap_signed(scaled, arith.width);
    }
    return out;
}

void DeeringForm::run(const LineInput& line, const ref::ArithConfig& arith, LineMetrics& metrics) const {
    LinearInterpolator lerp(line.setup, arith);
    for (long long t = 0; t < line.setup.pixels; ++t, lerp.advance()) {
        bool overflow = false;
        const std::array<ref::code_t, 3> n = lerp.output(overflow);
        metrics.add(t, normalise(n, arith, overflow), overflow);
    }
}

}  // namespace normgen::explore
