#pragma once
// The patent's datapath restarted every K pixels: the external unit reloads N(t), N(t+1) with
// exactly quantised slerp values, which bounds how far rounding errors can grow, at the price
// of 2 set-up normals per K pixels.
#include <normgen/explore/form.hpp>

namespace normgen::explore {

class RestartForm : public Form {
public:
    explicit RestartForm(long long period) : period_(period) {}
    std::string name() const override { return "restart:" + std::to_string(period_); }
    bool uses_cos_width() const override { return true; }
    bool uses_carry_in() const override { return true; }
    Cost cost(const ref::ArithConfig& arith, long long pixels) const override;
    void run(const LineInput& line, const ref::ArithConfig& arith, LineMetrics& metrics) const override;
    std::optional<ErrorBound> error_bound(const ref::ArithConfig& arith, const BoundDomain& domain) const override;
    std::optional<SetupNeeds> setup_needs(const ref::ArithConfig& arith, const BoundDomain& domain) const override;

private:
    long long period_;  // K >= 3
};

}  // namespace normgen::explore
