#pragma once
// Linear interpolation in W-bit fixed point, then exact renormalisation (division by the exact
// length, in double) and rounding to W bits: the best any interpolate-then-normalise design can
// do (it is "nlerp": its direction still differs from slerp by the interpolation's non-uniform
// angular speed).
#include <normgen/explore/form.hpp>

namespace normgen::explore {

class LinearRenormForm : public Form {
public:
    std::string name() const override { return "linear-renorm"; }
    bool uses_cos_width() const override { return false; }
    // Its external unit passes N_A and N_B through: no set-up to price.
    std::optional<SetupNeeds> setup_needs(const ref::ArithConfig&, const BoundDomain&) const override {
        return std::nullopt;
    }
    Cost cost(const ref::ArithConfig& arith, long long pixels) const override;
    void run(const LineInput& line, const ref::ArithConfig& arith, LineMetrics& metrics) const override;
};

}  // namespace normgen::explore
