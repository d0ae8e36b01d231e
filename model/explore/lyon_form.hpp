#pragma once
// Lyon (Apple TR #43, 1993), as the patent cites it: linear interpolation of the normal, then
// one first-order Taylor step of the normalisation, N' = N (3 - N.N) / 2, in W-bit fixed point.
// Exact only where |N| = 1; the residual grows as (1 - |N|^2)^2 towards the middle of the line.
#include <normgen/explore/form.hpp>

namespace normgen::explore {

class LyonForm : public Form {
public:
    std::string name() const override { return "lyon"; }
    bool uses_cos_width() const override { return false; }
    // Its external unit passes N_A and N_B through: no set-up to price.
    std::optional<SetupNeeds> setup_needs(const ref::ArithConfig&, const BoundDomain&) const override {
        return std::nullopt;
    }
    Cost cost(const ref::ArithConfig& arith, long long pixels) const override;
    void run(const LineInput& line, const ref::ArithConfig& arith, LineMetrics& metrics) const override;
};

// The squared length N.N of W-bit codes (frac W-2) through three multipliers whose products are
// cut to frac W-2 by the rounding mode, and two adders. Shared with the Deering model.
ref::wide_t squared_length(const std::array<ref::code_t, 3>& n, const ref::ArithConfig& arith);

// One pixel's normalisation N (3 - N.N) / 2 of the interpolated W-bit codes; `overflow` is set if a
// component does not fit W bits. The Verilog of tools/prior_art_rtl.py is checked against it.
std::array<ref::code_t, 3> lyon_normalise(const std::array<ref::code_t, 3>& n, const ref::ArithConfig& arith,
                                          bool& overflow);

}  // namespace normgen::explore
