#pragma once
// Throughput of a datapath (docs/exploration.md, "Depth, clock and rate"): its logic depth in gate
// levels, as Yosys `ltp -noff` counts them after ABC maps the generated Verilog onto 2-input gates
// and 2:1 multiplexers (tools/synth.py's flow), from a model fitted to that synthesis of the
// look-ahead datapath (model/rtl/lookahead_verilog.hpp; K = 1 is the patent's slice) at several
// W, C, K (tools/lookahead_rtl.py); then the clock at a stated gate delay and the rate.
#include <normgen/explore/form.hpp>

namespace normgen::explore {

// The delay model: every gate level gate_delay_ps, plus the register's clock-to-output and set-up
// register_overhead_ps, per clock (a 45 nm standard cell library's 2-input gates under typical load).
constexpr double gate_delay_ps = 30;
constexpr double register_overhead_ps = 100;

// Gate levels of the deepest stage of a multiply-add cut into `stages` pipeline stages: a W-bit
// register (times 2) by the coefficient's bits, ceil(coef_bits / stages) of them a stage, summed
// into the accumulator, and in the last stage the cut and the W-bit adder (the patent's
// multiplier 2 and adder 1 at stages = 1).
double multiply_add_levels(int width, int coef_bits, int stages = 1);

// lookahead:K's datapath (K = 1: the patent's).
double lookahead_depth_levels(const ref::ArithConfig& arith, int k);

// One more W-bit adder in series behind a multiply-add (Reinsch's N + D): an estimate, not
// synthesised (the two carry chains overlap, as the rows of an array multiplier do).
constexpr double extra_adder_levels = 4;

// Depth, the clock it allows and the normals per second at cycles_per_normal.
struct Throughput {
    double depth_levels = 0;
    double clock_mhz = 0;
    double normals_per_s = 0;
};
Throughput throughput(const Cost& cost);

}  // namespace normgen::explore
