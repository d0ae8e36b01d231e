#pragma once
// Synthesisable Verilog of the look-ahead datapath (explore::LookaheadForm, docs/exploration.md,
// "Look-ahead forms"): per component N(t) = 2 cos(K phi) N(t-K) - N(t-2K), the multiply-add cut
// into K pipeline stages. Stage s adds the partial products of its group of cos-code bits into an
// accumulator of W + C - 1 bits (the product's bits the cut keeps, and below them the ones whose
// carries reach it: everything is modulo 2^(W+C-1)); the last stage adds the rounding constant's
// effect, cuts to W bits and adds ~N(t-2K) + carry-in, as ref::slice_step does. A tap line of 2K
// registers (taps 0 .. 2K-1 hold N(t) .. N(t-2K+1)); the split of the C bits is
// explore::lookahead_stage_bits, which the depth model prices feeds stage s with N(t-K) at tap s-1 and the
// last stage with N(t-2K) at tap 2K-1.
#include <string>

#include <normgen/ref/fixed_point.hpp>

namespace normgen::rtl {

// Module `lookahead_component` (one of the three slices: its tap line and pipeline; register 13's
// code comes in as cos_q) and module `lookahead_datapath`: clk, load (shifts load_x/y/z into tap 0 and register 13's cos code
// from cos_in, which the unit holds through the 2K loads), outputs n_x/y/z = tap 0. While load is
// low, tap 0 takes the last stage's result. stages >= 1.
std::string lookahead_verilog(const ref::ArithConfig& arith, int stages);

}  // namespace normgen::rtl
