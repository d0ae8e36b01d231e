#include <normgen/explore/feedback_form.hpp>

#include <cmath>
#include <limits>

#include <normgen/explore/depth_model.hpp>
#include <normgen/explore/patent_form.hpp>

namespace normgen::explore {

Cost FeedbackForm::cost(const ref::ArithConfig& arith, long long pixels) const {
    Cost c = PatentForm().cost(arith, pixels);
    const long long residual = arith.cos_width - 1;
    c.register_bits += 3 * residual;  // one residual register per component
    c.adder_bits += 3 * residual;     // the residual enters the multiplier's array as one more row
    c.depth_levels = multiply_add_levels(arith.width, arith.cos_width + 1);
    return c;
}

void FeedbackForm::run(const LineInput& line, const ref::ArithConfig& arith, LineMetrics& metrics) const {
    const ref::LineSetup s = patent_setup(line.setup, arith);
    const int cut = arith.cos_frac_bits(), w = arith.width;
    const ref::wide_t half = arith.rounding == ref::Rounding::nearest ? ref::wide_t{1} << (cut - 1) : 0;
    std::array<ref::code_t, 3> prev = s.n0, cur = s.n1, next{};
    std::array<ref::wide_t, 3> residual{};
    metrics.add(0, s.n0, false);
    metrics.add(1, s.n1, false);
    for (long long t = 2; t < s.pixels; ++t) {
        bool overflow = false;
        for (int i = 0; i < 3; ++i) {
            const ref::wide_t product = ref::wide_t{s.cos_code} * (ref::wide_t{cur[i]} * 2) + residual[i];
            const ref::wide_t kept = (product + half) >> cut;  // floor, or round half up
            residual[i] = product - kept * (ref::wide_t{1} << cut);  // a left shift of a negative value is UB in C++17
            const ref::wide_t sum = kept - prev[i] - 1 + arith.carry_in;
            overflow |= !ref::fits_signed(sum, w);
            next[i] = ref::wrap_signed(sum, w);
        }
        metrics.add(t, next, overflow);
        prev = cur;
        cur = next;
    }
}

std::optional<ErrorBound> FeedbackForm::error_bound(const ref::ArithConfig& arith, const BoundDomain& domain) const {
    // The patent's bound with the cut's error moved into the differenced term (|r| <= 1/2 LSB
    // nearest, < 1 truncate; r before the first step is 0); the carry-in's bias (cin - 1 per
    // step) is not fed back and still adds up through U_j.
    const double lsb = arith.lsb(), root3 = std::sqrt(3.0);
    const double residual = arith.rounding == ref::Rounding::nearest ? 0.5 : 1.0;
    ErrorBound bound =
        bound_over_terms(*patent_terms(arith, domain, domain.pixels), root3 * lsb * domain.setup_error_lsb,
                         root3 * lsb * (1 - arith.carry_in), root3 * lsb * residual);
    if (!(bound.normal < 1 - lsb)) bound.normal = std::numeric_limits<double>::infinity();
    return bound;
}

}  // namespace normgen::explore
