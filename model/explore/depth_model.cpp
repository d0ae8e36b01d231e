#include <normgen/explore/depth_model.hpp>

#include <cmath>

#include <normgen/explore/lookahead_form.hpp>

namespace normgen::explore {

namespace {
// Least squares on Yosys 0.23 + ABC depths of the look-ahead datapath (docs/exploration.md, "Depth,
// clock and rate": the configurations, the measured depths and the model's error at each). The
// log2(stages) term is empirical: each doubling of K adds about 6 levels (every stage still adds
// into the full W + C - 1 bit accumulator).
constexpr double base = 6.616, per_stage_coef_bit = 1.334, per_width_bit = 1.756, per_doubling = 6.281;
}  // namespace

double multiply_add_levels(int width, int coef_bits, int stages) {
    const int deepest = lookahead_stage_bits(coef_bits, stages).front();  // the first stages get ceil(C / K)
    return base + per_stage_coef_bit * deepest + per_width_bit * width + per_doubling * std::log2(stages);
}

double lookahead_depth_levels(const ref::ArithConfig& arith, int k) {
    return multiply_add_levels(arith.width, arith.cos_width, k);
}

Throughput throughput(const Cost& cost) {
    Throughput t;
    t.depth_levels = cost.depth_levels;
    t.clock_mhz = 1e6 / (cost.depth_levels * gate_delay_ps + register_overhead_ps);
    t.normals_per_s = t.clock_mhz * 1e6 / cost.cycles_per_normal;
    return t;
}

}  // namespace normgen::explore
