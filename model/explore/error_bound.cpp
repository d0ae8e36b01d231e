#include <normgen/explore/error_bound.hpp>

#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <tuple>

#include <normgen/explore/sweep_grid.hpp>

namespace normgen::explore {

namespace {
constexpr double pi = 3.14159265358979323846;
// Relative margin for every libm result and double operation the bound uses: glibc documents
// sin, cos, acos, asin within 1-2 ulp (2.2e-16 each); 1e-13 covers chains of a few dozen.
constexpr double margin = 1e-13;
// Absolute slack on the final bound: the ideal the metric uses is the double rounding of
// cos(t phi) N_A + sin(t phi) N_K (a few 1e-16), and |ideal| = 1 within as much.
constexpr double ideal_slack = 1e-12;

// max |sin a| over [lo, hi], 0 <= lo <= hi.
double max_abs_sin(double lo, double hi) {
    lo = round_down(lo);
    hi = round_up(hi);
    if (hi - lo >= pi) return 1;
    const double first_peak = pi / 2 + pi * std::ceil((lo - pi / 2) / pi);  // the first pi/2 + k pi >= lo
    if (round_down(first_peak) <= hi) return 1;
    return std::min(1.0, round_up(std::max(std::fabs(std::sin(lo)), std::fabs(std::sin(hi)))));
}
}  // namespace

double round_up(double x) { return x >= 0 ? x * (1 + margin) + 1e-300 : x * (1 - margin); }
double round_down(double x) { return x >= 0 ? x * (1 - margin) : x * (1 + margin) - 1e-300; }

double ErrorBound::degrees() const {
    if (!(normal < 1)) return 180;
    return round_up(std::asin(round_up(normal)) * 180 / pi);
}

ChebyshevSums chebyshev_u_sums(long long pixels, double theta_lo, double theta_hi) {
    ChebyshevSums s;
    // sin theta >= min(sin lo, sin hi) on [lo, hi] within [0, pi].
    const double min_sin =
        theta_lo > 0 ? round_down(std::min(std::sin(theta_lo), std::sin(std::min(theta_hi, pi)))) : 0;
    const double max_difference = round_up(1 / std::cos(std::min(theta_hi, pi) / 2));
    double previous = 0;  // u_{j-1}
    // e(t), t <= n-1, takes u_{t-1}, u_{t-2} on the set-up and u_0 .. u_{t-2} on the steps.
    for (long long j = 0; j + 2 <= pixels; ++j) {
        const double m = static_cast<double>(j + 1);
        double u = m;
        if (min_sin > 0) u = std::min(m, round_up(max_abs_sin(m * theta_lo, m * theta_hi) / min_sin));
        if (j + 3 <= pixels) s.sum += u;
        if (j >= 1 && j + 3 <= pixels) s.difference_sum += std::min(max_difference, u + previous);
        if (j > 0) s.max_pair = std::max(s.max_pair, u + previous);
        else s.max_pair = std::max(s.max_pair, u);  // t = 2: u_1 + u_0 follows; t = 1 alone is 1
        previous = u;
    }
    s.sum = round_up(s.sum);
    s.max_pair = round_up(s.max_pair);
    s.difference_sum = round_up(s.difference_sum);
    return s;
}

namespace {
// Memo of chebyshev_u_sums: the width chooser asks for each (n, theta interval) once per width.
ChebyshevSums cached_sums(long long pixels, double theta_lo, double theta_hi) {
    static std::mutex mutex;
    static std::map<std::tuple<long long, double, double>, ChebyshevSums> cache;
    const auto key = std::make_tuple(pixels, theta_lo, theta_hi);
    {
        const std::lock_guard<std::mutex> lock(mutex);
        if (const auto it = cache.find(key); it != cache.end()) return it->second;
    }
    const ChebyshevSums sums = chebyshev_u_sums(pixels, theta_lo, theta_hi);
    const std::lock_guard<std::mutex> lock(mutex);
    if (cache.size() > 1000000) cache.clear();
    cache.emplace(key, sums);
    return sums;
}

ErrorBound combine(const ChebyshevSums& u, const RecurrenceErrorModel& m) {
    ErrorBound b;
    b.setup = round_up(m.setup_error * u.max_pair);
    b.rounding = round_up(m.step_error * u.sum + m.differenced_error * u.difference_sum);
    b.coefficient = round_up(2 * round_up(m.coefficient_error) * u.sum);
    b.normal = round_up(b.setup + b.rounding + b.coefficient) + ideal_slack;
    return b;
}
}  // namespace

std::shared_ptr<const std::vector<IntervalTerms>> interval_terms(const std::string& key, const BoundDomain& d,
                                                                 long long segment, const CoefficientModel& model,
                                                                 long long stride) {
    using Key =
        std::tuple<std::string, long long, long long, double, double, double, double, double, long long, long long>;
    static std::mutex mutex;
    static std::map<Key, std::shared_ptr<const std::vector<IntervalTerms>>> cache;
    const Key k{key,           d.min_pixels, d.pixels, d.psi.lo_deg, d.psi.hi_deg, d.setup_error_lsb, d.k_phi_min_rad,
                d.k_abs_error, segment,      stride};
    {
        const std::lock_guard<std::mutex> lock(mutex);
        if (const auto it = cache.find(k); it != cache.end()) return it->second;
    }
    auto terms = std::make_shared<std::vector<IntervalTerms>>();
    for (const PhiInterval& interval : phi_intervals(d)) {
        IntervalTerms t{interval, model(interval), {}};
        const long long pixels = (std::min(interval.span, segment) + stride - 1) / stride;
        t.sums = cached_sums(pixels, t.coefficient.theta_lo, t.coefficient.theta_hi);
        terms->push_back(t);
    }
    const std::lock_guard<std::mutex> lock(mutex);
    if (cache.size() > 4096) cache.clear();
    return cache.emplace(k, std::move(terms)).first->second;
}

ErrorBound bound_over_terms(const std::vector<IntervalTerms>& terms, double setup_error, double step_error,
                            double differenced_error) {
    ErrorBound worst;
    for (const IntervalTerms& t : terms) {
        RecurrenceErrorModel m = t.coefficient;
        m.setup_error = setup_error;
        m.step_error = step_error;
        m.differenced_error = differenced_error;
        ErrorBound b = combine(t.sums, m);
        if (b.normal > worst.normal || worst.span == 0) {
            b.phi_lo = t.interval.lo;
            b.phi_hi = t.interval.hi;
            b.span = t.interval.span;
            worst = b;
        }
    }
    return worst;
}

std::vector<PhiInterval> phi_intervals(const BoundDomain& d) {
    constexpr double to_rad = pi / 180;
    const PsiRange psi = d.psi;
    const double longest = static_cast<double>(d.pixels - 1), shortest = static_cast<double>(d.min_pixels - 1);
    std::vector<PhiInterval> intervals;
    // phi in degrees; every line of the domain has phi in [psi_lo / longest, psi_hi / shortest].
    auto add = [&](double lo_deg, double hi_deg) {
        PhiInterval i;
        i.lo = std::max(0.0, round_down(round_down(lo_deg * to_rad)));
        i.hi = round_up(round_up(hi_deg * to_rad));
        i.span = d.pixels;
        if (i.lo > 0) {
            const double steps = std::floor(round_up(round_up(psi.hi_deg * to_rad) / i.lo));
            if (steps < longest) i.span = std::max<long long>(d.min_pixels, static_cast<long long>(steps) + 1);
        }
        intervals.push_back(i);
    };
    // The grid of boundaries is fixed (geometric from 1e-8 degrees), so the intervals of a domain
    // are those of any larger domain, clipped: a bound over 3..n covers the one over 3..m < n.
    const double first = psi.lo_deg / longest, last = psi.hi_deg / shortest;
    constexpr double grid_start = 1e-8, ratio = 1.02;
    auto boundary = [&](double k) { return grid_start * std::pow(ratio, k); };  // one value per k, whatever the domain
    double k = first > grid_start ? std::floor(std::log(first / grid_start) / std::log(ratio)) : 0;
    while (boundary(k) <= first) ++k;
    for (double lo = first; lo < last; ++k) {
        const double hi = std::min(last, boundary(k));
        add(lo, hi);
        lo = hi;
    }
    if (intervals.empty()) add(first, last);  // a single angle and length
    return intervals;
}

}  // namespace normgen::explore
