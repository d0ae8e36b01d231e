#include <normgen/explore/reinsch_form.hpp>

#include <cmath>
#include <limits>

#include <normgen/explore/depth_model.hpp>
#include <normgen/explore/fixed_cut.hpp>
#include <normgen/ref/setup_unit.hpp>

namespace normgen::explore {

ScaledCoefficient scale_coefficient(double k, int cos_width) {
    ScaledCoefficient s;
    s.frac_bits = cos_width - 1;
    if (!(k > 0)) return s;
    int exponent = 0;
    std::frexp(k, &exponent);  // k = f 2^exponent, f in [0.5, 1)
    s.frac_bits = cos_width - exponent;
    // The exponent register overflows: the hardware can only hold k = 0.
    if (s.frac_bits >= (1 << reinsch_exponent_bits) - 8) return {0, cos_width - 1};
    const long double scaled = std::ldexp(static_cast<long double>(k), s.frac_bits);
    s.mantissa = static_cast<ref::code_t>(std::llround(scaled));
    if (s.mantissa >> cos_width) {  // rounded up to 2^C: one bit less of fraction
        s.mantissa >>= 1;
        --s.frac_bits;
    }
    return s;
}

ScaledCoefficient line_coefficient(const ref::LineSetup& setup, int cos_width) {
    if (setup.device_guard_bits >= 0) {  // the set-up unit's k, at the F that loaded N(0), N(1) (docs/setup-unit.md)
        const ref::SetupUnit unit(setup.na, setup.nb, setup.pixels,
                                  ref::setup_unit_widths(setup.device_frac_bits, 0, ref::max_counter_width));
        const ref::UnitCoefficient k = unit.coefficient_k(cos_width, (1 << reinsch_exponent_bits) - 8);
        return {k.mantissa, k.frac_bits};
    }
    const double half_phi_sin = std::sin(setup.phi / 2);
    return scale_coefficient(4 * half_phi_sin * half_phi_sin, cos_width);
}

Cost ReinschForm::cost(const ref::ArithConfig& arith, long long) const {
    Cost c;
    c.multipliers = 3;
    c.adders = 6;  // D - kN and N + D per slice
    c.multiplier_cells = 3LL * arith.cos_width * arith.width;
    c.adder_bits = 6LL * arith.width;
    // k's per-line exponent: the product is shifted by a variable amount before the cut.
    c.shifter_mux_bits = 3LL * (arith.width + arith.cos_width) * reinsch_exponent_bits;
    c.register_bits = 6LL * arith.width + arith.cos_width + reinsch_exponent_bits;
    c.pipeline_stages = 3;  // multiplier, subtractor, adder
    c.setup_normals = 2;
    // k N through the exponent's shifter (a multiplexer level per bit), then D - kN, then N + D.
    c.depth_levels = multiply_add_levels(arith.width, arith.cos_width) + reinsch_exponent_bits + extra_adder_levels;
    return c;
}

void ReinschForm::run(const LineInput& line, const ref::ArithConfig& arith, LineMetrics& metrics) const {
    const ref::LineSetup s = patent_setup(line.setup, arith);
    const ScaledCoefficient k = line_coefficient(s, arith.cos_width);
    const int w = arith.width;
    std::array<ref::code_t, 3> n = s.n1, d{};
    for (int i = 0; i < 3; ++i) d[i] = s.n1[i] - s.n0[i];  // the set-up loads D(1) = N(1) - N(0)
    metrics.add(0, s.n0, false);
    metrics.add(1, s.n1, false);
    for (long long t = 2; t < s.pixels; ++t) {
        bool overflow = false;
        for (int i = 0; i < 3; ++i) {
            const ref::wide_t product = cut_low_bits(ref::wide_t{k.mantissa} * n[i], k.frac_bits, arith.rounding);
            const ref::wide_t d_next = d[i] - product;
            const ref::wide_t n_next = n[i] + ref::wrap_signed(d_next, w);
            overflow |= !ref::fits_signed(d_next, w) || !ref::fits_signed(n_next, w);
            d[i] = ref::wrap_signed(d_next, w);
            n[i] = ref::wrap_signed(n_next, w);
        }
        metrics.add(t, n, overflow);
    }
}

RecurrenceErrorModel reinsch_coefficient_model(const ref::ArithConfig& arith, double phi_lo, double phi_hi,
                                               const BoundDomain& domain) {
    // k_q within setup_error_lsb of its C-bit significand's LSB, <= 2 E k 2^-C; + the double k.
    const double relative = 2 * domain.setup_error_lsb * std::ldexp(1.0, -arith.cos_width) + std::ldexp(1.0, -48);
    // Below this k the exponent register overflows and the form holds k = 0 (scale_coefficient).
    const double k_floor = std::ldexp(1.0, arith.cos_width - ((1 << reinsch_exponent_bits) - 8));
    const double s_lo = std::sin(phi_lo / 2), s_hi = std::sin(phi_hi / 2);
    const double k_lo = round_down(4 * s_lo * s_lo), k_hi = round_up(4 * s_hi * s_hi);
    // |k - k_q| while k_q is not flushed to 0: relative, or below k_phi_min the unit's absolute
    // error and then the rounding to C significant bits.
    double k_error = round_up(k_hi * relative);
    if (phi_lo < domain.k_phi_min_rad)
        k_error = std::max(k_error, round_up(domain.k_abs_error + (k_hi + domain.k_abs_error) * relative));
    RecurrenceErrorModel m;
    m.coefficient_error = round_up(k_error / 2);  // |c - c_q| = |k - k_q| / 2
    double kq_lo = std::max(0.0, round_down(k_lo - k_error));
    const double kq_hi = round_up(k_hi + k_error);
    if (k_lo < round_up(k_floor + k_error)) {  // the unit's k may fall below the exponent's range: k_q = 0
        m.coefficient_error = std::max(m.coefficient_error, round_up(std::min(k_hi, k_floor + k_error) / 2));
        kq_lo = 0;
    }
    // c_q = 1 - k_q / 2 = cos theta: theta = 2 asin(sqrt(k_q) / 2).
    m.theta_lo = kq_lo > 0 ? round_down(2 * std::asin(round_down(std::sqrt(kq_lo) / 2))) : 0;
    m.theta_hi = round_up(2 * std::asin(std::min(1.0, round_up(std::sqrt(kq_hi) / 2))));
    return m;
}

std::optional<SetupNeeds> reinsch_setup_needs(const Form& form, const ref::ArithConfig& arith,
                                              const BoundDomain& domain) {
    SetupNeeds needs = recurrence_setup_needs(form, arith, domain);
    needs.coef_is_k = true;
    needs.coef_exp_bits = reinsch_exponent_bits;
    return needs;
}

std::optional<SetupNeeds> ReinschForm::setup_needs(const ref::ArithConfig& arith, const BoundDomain& domain) const {
    return reinsch_setup_needs(*this, arith, domain);
}

std::shared_ptr<const std::vector<IntervalTerms>> reinsch_terms(const ref::ArithConfig& arith,
                                                                const BoundDomain& domain) {
    return interval_terms("k C=" + std::to_string(arith.cos_width), domain, domain.pixels, [&](const PhiInterval& phi) {
        return reinsch_coefficient_model(arith, phi.lo, phi.hi, domain);
    });
}

// The same recurrence with 2 c_q = 2 - k_q (docs/error-bound.md): the cut of k N to N's LSB is
// the only rounding, and k keeps C significant bits, so |k - k_q| <= 2 E k 2^-C for a set-up
// error of E LSB (k 2^-C when correctly rounded).
std::optional<ErrorBound> ReinschForm::error_bound(const ref::ArithConfig& arith, const BoundDomain& domain) const {
    const double lsb = arith.lsb(), root3 = std::sqrt(3.0);
    ErrorBound bound = bound_over_terms(*reinsch_terms(arith, domain), root3 * lsb * domain.setup_error_lsb,
                                        root3 * lsb * (arith.rounding == ref::Rounding::nearest ? 0.5 : 1.0));
    // No register wraps: |N| <= 1 + bound, and |D| = |N(t) - N(t-1)| <= 2 sin(phi/2) + 2 bound <= sqrt 2 + 2 bound.
    if (!(bound.normal < std::min(1 - lsb, (2 - lsb - std::sqrt(2.0)) / 2)))
        bound.normal = std::numeric_limits<double>::infinity();
    return bound;
}

}  // namespace normgen::explore
