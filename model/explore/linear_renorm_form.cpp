#include <normgen/explore/linear_renorm_form.hpp>

#include <normgen/explore/depth_model.hpp>
#include <normgen/explore/linear_interpolator.hpp>
#include <normgen/ref/reference_line.hpp>

namespace normgen::explore {

Cost LinearRenormForm::cost(const ref::ArithConfig& arith, long long pixels) const {
    Cost c;
    c.multipliers = 6;  // three squares, three scalings; the exact 1/sqrt unit is not counted
    c.adders = 5;
    c.multiplier_cells = 6LL * arith.width * arith.width;
    c.adder_bits = 3LL * (arith.width + interpolator_guard_bits(pixels)) + 2LL * arith.width;
    c.register_bits = LinearInterpolator::register_bits(arith, pixels);
    c.pipeline_stages = 5;  // square, add, add, 1/sqrt, scale
    c.setup_normals = 2;
    c.depth_levels = multiply_add_levels(arith.width, arith.width);  // pipelined; the 1/sqrt unit not counted
    return c;
}

void LinearRenormForm::run(const LineInput& line, const ref::ArithConfig& arith, LineMetrics& metrics) const {
    LinearInterpolator lerp(line.setup, arith);
    for (long long t = 0; t < line.setup.pixels; ++t, lerp.advance()) {
        bool overflow = false;
        const ref::Vec3 v = ref::decode_normal(lerp.output(overflow), arith);
        const double length = ref::norm(v);
        metrics.add(t, quantize_normal(length > 0 ? (1.0 / length) * v : v, arith), overflow);
    }
}

}  // namespace normgen::explore
