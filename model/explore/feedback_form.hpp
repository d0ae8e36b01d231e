#pragma once
// The patent's recurrence with error-feedback (noise-shaped) rounding (docs/error-bound.md): the C-1 low
// bits that multiplier 2/6/10's cut drops are kept in a residual register per component and added
// to the next product of the same component before its cut,
//   P'(t) = 2 c_code N(t) + r(t-1),  N(t+1) = cut(P'(t)) - N(t-1) - 1 + cin,  r(t) = P'(t) - cut(P'(t)) 2^(C-1).
// The step error becomes r(t-1) - r(t): a first difference, i.e. the noise transfer gains a zero
// (1 - z^-1) at z = 1 against the recurrence's double pole there, and the rounding grows as t
// instead of t^2 (docs/error-bound.md). The quantisation of cos phi still grows as t^2.
#include <normgen/explore/form.hpp>

namespace normgen::explore {

class FeedbackForm : public Form {
public:
    std::string name() const override { return "feedback"; }
    bool uses_cos_width() const override { return true; }
    bool uses_carry_in() const override { return true; }
    Cost cost(const ref::ArithConfig& arith, long long pixels) const override;
    void run(const LineInput& line, const ref::ArithConfig& arith, LineMetrics& metrics) const override;
    std::optional<ErrorBound> error_bound(const ref::ArithConfig& arith, const BoundDomain& domain) const override;
};

}  // namespace normgen::explore
