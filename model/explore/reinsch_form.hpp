#pragma once
// Reinsch's difference form of the same recurrence ("magic circle"):
//   D(t+1) = D(t) - k N(t),   N(t+1) = N(t) + D(t+1),   k = 2 - 2 cos(phi) = 4 sin^2(phi/2).
// Equivalent to equation (7) in exact arithmetic, but k ~ phi^2 is stored in a C-bit register
// with its own per-line exponent, so it keeps C significant bits where cos(phi) -> 1 loses them.
// Three multipliers (k N), six adders, D registers in N's format instead of the N(t-1) registers.
#include <normgen/explore/form.hpp>

namespace normgen::explore {

// k = 2 - 2 cos(phi) as a C-bit unsigned mantissa and the position of its binary point.
struct ScaledCoefficient {
    ref::code_t mantissa = 0;  // in [2^(C-1), 2^C), or 0 when phi = 0
    int frac_bits = 0;         // k = mantissa * 2^-frac_bits
};
ScaledCoefficient scale_coefficient(double k, int cos_width);
// k = 4 sin^2(phi/2) of a line's set-up, scaled: what both Reinsch forms load.
ScaledCoefficient line_coefficient(const ref::LineSetup& setup, int cos_width);

class ReinschForm : public Form {
public:
    std::string name() const override { return "reinsch"; }
    bool uses_cos_width() const override { return true; }
    Cost cost(const ref::ArithConfig& arith, long long pixels) const override;
    void run(const LineInput& line, const ref::ArithConfig& arith, LineMetrics& metrics) const override;
    std::optional<ErrorBound> error_bound(const ref::ArithConfig& arith, const BoundDomain& domain) const override;
    std::optional<SetupNeeds> setup_needs(const ref::ArithConfig& arith, const BoundDomain& domain) const override;
};

// The coefficient part of the bound of both Reinsch forms on one phi interval: |c - c_q| with
// c_q = 1 - k_q/2, and the interval of acos(c_q) (docs/error-bound.md).
RecurrenceErrorModel reinsch_coefficient_model(const ref::ArithConfig& arith, double phi_lo, double phi_hi,
                                               const BoundDomain& domain);
// k on C significant bits and its exponent, N(0), N(1) on W: both Reinsch forms' external unit.
std::optional<SetupNeeds> reinsch_setup_needs(const Form& form, const ref::ArithConfig& arith,
                                              const BoundDomain& domain);
// Its per-interval terms over a domain (k's code for C and the set-up error).
std::shared_ptr<const std::vector<IntervalTerms>> reinsch_terms(const ref::ArithConfig& arith,
                                                                const BoundDomain& domain);

// Bits of the exponent register: frac_bits of k stays below 2^7 for every line the sweep accepts.
constexpr int reinsch_exponent_bits = 7;

}  // namespace normgen::explore
