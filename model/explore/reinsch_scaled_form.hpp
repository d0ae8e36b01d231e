#pragma once
// Reinsch's difference form with D carried on G guard bits below N's LSB (docs/exploration.md):
//   D(t+1) = D(t) - k N(t)               (k N cut to D's LSB, 2^-(W-2+G))
//   N(t+1) = N(t) + D(t+1) rounded to N's format.
// The cut of k N now injects 2^-G LSB per step, which still grows as t^2 through U_m; the
// rounding of D into N is taken back by the next step's D (its residual stays in D), so it
// reaches pixel t only through differences U_j - U_{j-1}, which stay below 1/cos(theta/2):
// linear growth (docs/error-bound.md).
#include <normgen/explore/form.hpp>

namespace normgen::explore {

class ReinschScaledForm : public Form {
public:
    explicit ReinschScaledForm(int guard_bits) : guard_bits_(guard_bits) {}
    std::string name() const override { return "reinsch-scaled:" + std::to_string(guard_bits_); }
    bool uses_cos_width() const override { return true; }
    Cost cost(const ref::ArithConfig& arith, long long pixels) const override;
    void run(const LineInput& line, const ref::ArithConfig& arith, LineMetrics& metrics) const override;
    std::optional<ErrorBound> error_bound(const ref::ArithConfig& arith, const BoundDomain& domain) const override;
    std::optional<SetupNeeds> setup_needs(const ref::ArithConfig& arith, const BoundDomain& domain) const override;

private:
    int guard_bits_;  // G, 0 .. max_reinsch_guard_bits
};

// W + G stays within a 64-bit code.
constexpr int max_reinsch_guard_bits = 14;

}  // namespace normgen::explore
