#pragma once
// The patent's direct recurrence N(t+1) = 2 cos(phi) N(t) - N(t-1) (equation 7), through the
// reference block functions (ref::slice_step), so it is bit-exact with ref::reference_line.
// Carry-in 0 is the literal adder (open point 1), carry-in 1 the corrected one.
#include <normgen/explore/form.hpp>

namespace normgen::explore {

class PatentForm : public Form {
public:
    std::string name() const override { return "patent"; }
    bool uses_cos_width() const override { return true; }
    bool uses_carry_in() const override { return true; }
    Cost cost(const ref::ArithConfig& arith, long long pixels) const override;
    void run(const LineInput& line, const ref::ArithConfig& arith, LineMetrics& metrics) const override;
    std::optional<ErrorBound> error_bound(const ref::ArithConfig& arith, const BoundDomain& domain) const override;
};

// The coefficient part on one phi interval: |cos phi - c_q| of register 13's code, delivered
// within setup_error_lsb of its LSB, and the interval of acos(c_q). Shared with the feedback form.
RecurrenceErrorModel patent_coefficient_model(const ref::ArithConfig& arith, double phi_lo, double phi_hi,
                                              double setup_error_lsb);
// The largest |error| one step of the cut and the adder injects, LSB of N (shared with lookahead).
double patent_step_error_lsb(const ref::ArithConfig& arith);
// The bound of the patent's recurrence over the domain's lines, each run for at most `segment`
// pixels from loaded normals (N(0), N(1), then segment - 2 steps). Shared with restart.
ErrorBound patent_recurrence_bound(const ref::ArithConfig& arith, const BoundDomain& domain, long long segment);
// Its per-interval terms (register 13's code for C and the set-up error), shared with feedback.
std::shared_ptr<const std::vector<IntervalTerms>> patent_terms(const ref::ArithConfig& arith, const BoundDomain& domain,
                                                               long long segment);

// The recurrence from the loaded N(t0-1) = prev, N(t0) = cur, for pixels t0+1 .. end-1. Shared
// with the restart form.
void run_recurrence(std::array<ref::code_t, 3> prev, std::array<ref::code_t, 3> cur, ref::code_t cos_code, long long t0,
                    long long end, const ref::ArithConfig& arith, LineMetrics& metrics);

}  // namespace normgen::explore
