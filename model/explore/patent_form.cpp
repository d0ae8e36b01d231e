#include <normgen/explore/patent_form.hpp>

#include <cmath>
#include <limits>

#include <normgen/explore/depth_model.hpp>
#include <normgen/ref/datapath.hpp>

namespace normgen::explore {

Cost PatentForm::cost(const ref::ArithConfig& arith, long long) const {
    Cost c;
    c.multipliers = 3;  // 2, 6, 10
    c.adders = 3;       // 1, 5, 9
    c.multiplier_cells = 3LL * arith.cos_width * arith.width;  // C x W: input 2's grounded LSB needs no cells
    c.adder_bits = 3LL * arith.width;
    c.register_bits = 6LL * arith.width + arith.cos_width;  // 3/4/7/8/11/12 and 13
    c.pipeline_stages = 2;  // multiplier, then adder, in one clock
    c.setup_normals = 2;    // N(0), N(1)
    c.depth_levels = lookahead_depth_levels(arith, 1);
    return c;
}

namespace {
template <typename Step>
void recurrence_loop(std::array<ref::code_t, 3> prev, std::array<ref::code_t, 3> cur, ref::code_t cos_code,
                     long long t0, long long end, const ref::ArithConfig& arith, LineMetrics& metrics, Step step) {
    const ref::ArithConfig a = arith;  // a local copy: no reloads after the metric stores
    std::array<ref::code_t, 3> next{};
    for (long long t = t0 + 1; t < end; ++t) {
        bool overflow = false;
        for (int i = 0; i < 3; ++i) {
            const ref::StepResult r = step(prev[i], cur[i], cos_code, a);
            next[i] = r.next;
            overflow |= r.result_overflow;
        }
        metrics.add(t, next, overflow);
        prev = cur;
        cur = next;
    }
}
}  // namespace

void run_recurrence(std::array<ref::code_t, 3> prev, std::array<ref::code_t, 3> cur, ref::code_t cos_code, long long t0,
                    long long end, const ref::ArithConfig& arith, LineMetrics& metrics) {
    // 64-bit products where they are exact (tests: NarrowStep.*), 128-bit otherwise.
    if (ref::narrow_step_exact(arith))
        recurrence_loop(prev, cur, cos_code, t0, end, arith, metrics, ref::slice_step_narrow);
    else recurrence_loop(prev, cur, cos_code, t0, end, arith, metrics, ref::slice_step);
}

void PatentForm::run(const LineInput& line, const ref::ArithConfig& arith, LineMetrics& metrics) const {
    const ref::LineSetup s = patent_setup(line.setup, arith);
    metrics.add(0, s.n0, false);
    metrics.add(1, s.n1, false);
    run_recurrence(s.n0, s.n1, s.cos_code, 1, s.pixels, arith, metrics);
}

namespace {
// The largest |error| one step of the cut and the adder injects, in LSB of N: the cut of a
// product that is a multiple of 2^-(C-2) LSB (floor, or floor(y + 1/2)), then the carry-in's
// bias cin - 1 (docs/error-bound.md).
double step_error_lsb(const ref::ArithConfig& arith) {
    const double granule = std::ldexp(1.0, -(arith.cos_width - 2));
    const double bias = 1.0 - arith.carry_in;
    if (arith.rounding == ref::Rounding::truncate) return 1 - granule + bias;  // in [-(1 - granule), 0]
    return 0.5 + bias;                                                          // in (-1/2, 1/2]
}

// |cos phi - c_q| over [phi_lo, phi_hi] when register 13 is loaded with a code within
// `setup_error_lsb` of its LSB of a cos within 1 ulp. Where one code alone is that close to every
// cos phi of the interval (cos is monotone), the error is its larger distance to the ends, which
// near phi = 0, where cos phi rounds to 1, is 1 - cos phi_hi rather than the whole reach.
double cos_code_error(const ref::ArithConfig& arith, double phi_lo, double phi_hi, double setup_error_lsb) {
    constexpr double libm = 0x1p-52;
    const double lsb = std::ldexp(1.0, -arith.cos_frac_bits()), reach = setup_error_lsb * lsb;
    const double cos_hi = std::cos(phi_lo) + libm, cos_lo = std::cos(phi_hi) - libm;
    const double first = std::ceil((cos_lo - reach - libm) / lsb), last = std::floor((cos_hi + reach + libm) / lsb);
    if (first != last) return reach + libm;
    const double c_q = first * lsb;
    return std::min(reach, round_up(std::max(std::fabs(cos_hi - c_q), std::fabs(cos_lo - c_q)))) + libm;
}
}  // namespace

double patent_step_error_lsb(const ref::ArithConfig& arith) { return step_error_lsb(arith); }

RecurrenceErrorModel patent_coefficient_model(const ref::ArithConfig& arith, double phi_lo, double phi_hi,
                                              double setup_error_lsb) {
    RecurrenceErrorModel m;
    m.coefficient_error = cos_code_error(arith, phi_lo, phi_hi, setup_error_lsb);
    const double cos_hi = std::min(1.0, round_up(std::cos(phi_lo) + m.coefficient_error));
    const double cos_lo = std::max(0.0, round_down(std::cos(phi_hi) - m.coefficient_error));
    m.theta_lo = cos_hi >= 1 ? 0 : round_down(std::acos(cos_hi));
    m.theta_hi = round_up(std::acos(cos_lo));
    return m;
}

std::shared_ptr<const std::vector<IntervalTerms>> patent_terms(const ref::ArithConfig& arith, const BoundDomain& domain,
                                                               long long segment) {
    return interval_terms("cos C=" + std::to_string(arith.cos_width), domain, segment, [&](const PhiInterval& phi) {
        return patent_coefficient_model(arith, phi.lo, phi.hi, domain.setup_error_lsb);
    });
}

ErrorBound patent_recurrence_bound(const ref::ArithConfig& arith, const BoundDomain& domain, long long segment) {
    const double lsb = arith.lsb(), root3 = std::sqrt(3.0);
    // No saturation of the loads: |component| <= 1 < 2 - LSB.
    ErrorBound bound = bound_over_terms(*patent_terms(arith, domain, segment), root3 * lsb * domain.setup_error_lsb,
                                        root3 * lsb * step_error_lsb(arith));
    // The analysis assumes no register wraps: every component within 1 + bound of the origin.
    if (!(bound.normal < 1 - lsb)) bound.normal = std::numeric_limits<double>::infinity();
    return bound;
}

std::optional<ErrorBound> PatentForm::error_bound(const ref::ArithConfig& arith, const BoundDomain& domain) const {
    return patent_recurrence_bound(arith, domain, domain.pixels);
}

}  // namespace normgen::explore
