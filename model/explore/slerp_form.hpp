#pragma once
// Exact slerp in double, rounded to the nearest W-bit code: the accuracy floor of a W-bit
// output register, against which every other form is measured. Every normal comes from the
// external unit (its rotation engines, one normal a clock, price_setup_unit); the datapath is
// the output register.
#include <normgen/explore/form.hpp>

namespace normgen::explore {

class SlerpForm : public Form {
public:
    std::string name() const override { return "slerp"; }
    bool uses_cos_width() const override { return false; }
    bool uses_rounding() const override { return false; }  // always to nearest
    Cost cost(const ref::ArithConfig& arith, long long pixels) const override;
    void run(const LineInput& line, const ref::ArithConfig& arith, LineMetrics& metrics) const override;
    std::optional<ErrorBound> error_bound(const ref::ArithConfig& arith, const BoundDomain& domain) const override;
    std::optional<SetupNeeds> setup_needs(const ref::ArithConfig& arith, const BoundDomain& domain) const override;
};

}  // namespace normgen::explore
