#pragma once
// Exact slerp in double, rounded to the nearest W-bit code: the accuracy floor of a W-bit
// output register, against which every other form is measured. Its cost assumes N_A, N_K and
// a phase accumulator in registers and a sin/cos unit (not counted) feeding 6 multipliers.
#include "form.hpp"

namespace normgen::explore {

class SlerpForm : public Form {
public:
    std::string name() const override { return "slerp"; }
    bool uses_cos_width() const override { return false; }
    bool uses_rounding() const override { return false; }  // always to nearest
    Cost cost(const ref::ArithConfig& arith, long long pixels) const override;
    void run(const LineInput& line, const ref::ArithConfig& arith, LineMetrics& metrics) const override;
    std::optional<ErrorBound> error_bound(const ref::ArithConfig& arith, const BoundDomain& domain) const override;
};

}  // namespace normgen::explore
