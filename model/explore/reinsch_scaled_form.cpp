#include <normgen/explore/reinsch_scaled_form.hpp>

#include <cmath>
#include <limits>

#include <normgen/explore/depth_model.hpp>
#include <normgen/explore/fixed_cut.hpp>
#include <normgen/explore/reinsch_form.hpp>

namespace normgen::explore {

Cost ReinschScaledForm::cost(const ref::ArithConfig& arith, long long) const {
    const int w = arith.width, d = arith.width + guard_bits_;
    Cost c;
    c.multipliers = 3;
    c.adders = 6;  // D - kN on W + G bits, N + D on W bits, per slice
    c.multiplier_cells = 3LL * arith.cos_width * w;
    c.adder_bits = 3LL * d + 3LL * w;
    c.register_bits = 3LL * w + 3LL * d + arith.cos_width + reinsch_exponent_bits;  // N, D, k, its exponent
    c.shifter_mux_bits = 3LL * (w + arith.cos_width) * reinsch_exponent_bits;
    c.pipeline_stages = 3;
    c.setup_normals = 2;
    c.depth_levels =
        multiply_add_levels(d, arith.cos_width) + reinsch_exponent_bits + extra_adder_levels;  // as reinsch's
    return c;
}

void ReinschScaledForm::run(const LineInput& line, const ref::ArithConfig& arith, LineMetrics& metrics) const {
    const ref::LineSetup s = patent_setup(line.setup, arith);
    const ScaledCoefficient k = line_coefficient(s, arith.cos_width);
    const int w = arith.width, d_width = arith.width + guard_bits_;
    std::array<ref::code_t, 3> n = s.n1, d{};
    for (int i = 0; i < 3; ++i) d[i] = (s.n1[i] - s.n0[i]) * (ref::code_t{1} << guard_bits_);  // D(1), exact
    metrics.add(0, s.n0, false);
    metrics.add(1, s.n1, false);
    for (long long t = 2; t < s.pixels; ++t) {
        bool overflow = false;
        for (int i = 0; i < 3; ++i) {
            const ref::wide_t product =
                cut_low_bits(ref::wide_t{k.mantissa} * n[i], k.frac_bits - guard_bits_, arith.rounding);
            const ref::wide_t d_next = d[i] - product;
            const ref::wide_t n_next =
                n[i] + cut_low_bits(ref::wrap_signed(d_next, d_width), guard_bits_, arith.rounding);
            overflow |= !ref::fits_signed(d_next, d_width) || !ref::fits_signed(n_next, w);
            d[i] = ref::wrap_signed(d_next, d_width);
            n[i] = ref::wrap_signed(n_next, w);
        }
        metrics.add(t, n, overflow);
    }
}

std::optional<SetupNeeds> ReinschScaledForm::setup_needs(const ref::ArithConfig& arith,
                                                         const BoundDomain& domain) const {
    return reinsch_setup_needs(*this, arith, domain);
}

std::optional<ErrorBound> ReinschScaledForm::error_bound(const ref::ArithConfig& arith,
                                                         const BoundDomain& domain) const {
    const double lsb = arith.lsb(), root3 = std::sqrt(3.0);
    const double cut = arith.rounding == ref::Rounding::nearest ? 0.5 : 1.0;
    ErrorBound bound = bound_over_terms(*reinsch_terms(arith, domain), root3 * lsb * domain.setup_error_lsb,
                                        root3 * std::ldexp(lsb, -guard_bits_) * cut,  // k N cut to D's LSB
                                        root3 * lsb * cut);                           // D rounded into N
    // No wrap: |N| <= 1 + bound; |D| = |N(t) - N(t-1) - rho| <= sqrt 2 + 2 bound + LSB.
    if (!(bound.normal < std::min(1 - lsb, (2 - 2 * lsb - std::sqrt(2.0)) / 2)))
        bound.normal = std::numeric_limits<double>::infinity();
    return bound;
}

}  // namespace normgen::explore
