#pragma once
// Look-ahead forms lookahead:K (docs/exploration.md, "Look-ahead forms"; docs/error-bound.md):
// because N(t) = A cos(t phi) + B sin(t phi), N(t) = 2 cos(K phi) N(t-K) - N(t-2K) for any K.
// The datapath is the patent's slice (ref::slice_step, register 13 holding cos(K phi)) run as K
// interleaved recurrences, each stepping K phi, one normal per clock between them; each
// sub-sequence has K clocks per update, so the multiply-add is cut into K pipeline stages
// (model/rtl/lookahead_verilog.hpp). The set-up delivers N(0) .. N(2K-1) and cos(K phi).
#include <vector>

#include <normgen/explore/form.hpp>

namespace normgen::explore {

class LookaheadForm : public Form {
public:
    explicit LookaheadForm(int k) : k_(k) {}
    std::string name() const override { return "lookahead:" + std::to_string(k_); }
    bool uses_cos_width() const override { return true; }
    bool uses_carry_in() const override { return true; }
    Cost cost(const ref::ArithConfig& arith, long long pixels) const override;
    void run(const LineInput& line, const ref::ArithConfig& arith, LineMetrics& metrics) const override;
    std::optional<ErrorBound> error_bound(const ref::ArithConfig& arith, const BoundDomain& domain) const override;
    std::optional<SetupNeeds> setup_needs(const ref::ArithConfig& arith, const BoundDomain& domain) const override;
    std::string setup_assumption() const override;
    int coefficient_angle_multiple() const override { return k_; }
    int k() const { return k_; }

private:
    int k_;  // 1 .. max_lookahead
};

constexpr int max_lookahead = 64;

// The cos code's bits per pipeline stage, lowest bits first: sizes summing to C, differing by at
// most one, the larger first, so the last stage, which also cuts and adds, never gets more (0 where
// C < K). The Verilog (model/rtl/lookahead_verilog.hpp) and the depth model use it.
std::vector<int> lookahead_stage_bits(int cos_width, int stages);

// Register 13's code of cos(K phi) for a line of the set-up's phi: nearest, as ref::setup_line
// codes cos phi (saturated to [0, 2^C - 1]: K phi is below 90 degrees on every line with a
// recurrence step).
ref::code_t lookahead_cos_code(double phi, int k, const ref::ArithConfig& arith);

}  // namespace normgen::explore
