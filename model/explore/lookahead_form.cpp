#include <normgen/explore/lookahead_form.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include <normgen/explore/depth_model.hpp>
#include <normgen/explore/patent_form.hpp>
#include <normgen/ref/datapath.hpp>
#include <normgen/ref/input_error.hpp>

namespace normgen::explore {

std::vector<int> lookahead_stage_bits(int cos_width, int stages) {
    std::vector<int> bits(static_cast<std::size_t>(stages), cos_width / stages);
    for (int s = 0; s < cos_width % stages; ++s) ++bits[static_cast<std::size_t>(s)];
    return bits;
}

ref::code_t lookahead_cos_code(double phi, int k, const ref::ArithConfig& arith) {
    return ref::quantize(std::cos(static_cast<double>(k) * phi), arith.cos_frac_bits(), 0, arith.cos_max_code());
}

// The patent's three multipliers and adders, the multiply-add cut into K stages: per component a
// tap line of 2K normals (N(t) .. N(t-2K+1)) and K-1 accumulators of W + C - 1 bits between the
// stages (model/rtl/lookahead_verilog.hpp); register 13.
Cost LookaheadForm::cost(const ref::ArithConfig& arith, long long pixels) const {
    Cost c;
    const long long w = arith.width, cw = arith.cos_width, k = k_;
    c.multipliers = 3;
    c.adders = 3;
    c.multiplier_cells = 3 * cw * w;
    c.adder_bits = 3 * w;
    c.register_bits = 3 * (2 * k * w + (k - 1) * (w + cw - 1)) + cw;
    c.pipeline_stages = 2;  // multiplier and adder, cut into K clocks
    c.setup_normals = std::min<long long>(pixels, 2 * k);
    c.depth_levels = lookahead_depth_levels(arith, k_);
    return c;
}

std::optional<SetupNeeds> LookaheadForm::setup_needs(const ref::ArithConfig& arith, const BoundDomain& domain) const {
    SetupNeeds needs = recurrence_setup_needs(*this, arith, domain);
    needs.normals_per_line = std::min<long long>(domain.pixels, 2LL * k_);
    return needs;
}

std::string LookaheadForm::setup_assumption() const {
    return "set-up: cos(K phi) within the unit's proven cos phi error, as its rotation by t phi at t = K "
           "(docs/error-bound.md); ref::SetupUnit does not model it";
}

namespace {
template <typename Step>
void interleaved_loop(std::vector<std::array<ref::code_t, 3>>& taps, ref::code_t cos_code, long long k, long long end,
                      const ref::ArithConfig& arith, LineMetrics& metrics, Step step) {
    const ref::ArithConfig a = arith;  // a local copy: no reloads after the metric stores
    const long long period = 2 * k;   // taps[t mod 2K] holds N(t) for the last 2K pixels
    for (long long t = period; t < end; ++t) {
        std::array<ref::code_t, 3>& oldest = taps[static_cast<std::size_t>(t % period)];  // N(t-2K), then N(t)
        const std::array<ref::code_t, 3>& middle = taps[static_cast<std::size_t>((t - k) % period)];  // N(t-K)
        bool overflow = false;
        for (int i = 0; i < 3; ++i) {
            const ref::StepResult r = step(oldest[i], middle[i], cos_code, a);
            oldest[i] = r.next;
            overflow |= r.result_overflow;
        }
        metrics.add(t, oldest, overflow);
    }
}
}  // namespace

void LookaheadForm::run(const LineInput& line, const ref::ArithConfig& arith, LineMetrics& metrics) const {
    if (line.setup.device_guard_bits != ref::setup_exact)
        // `setup` twice: the error line tells each of its two appearances as the option.
        throw FieldError(
            {"setup", "setup"},
            "setup device: " + name() + " has no model of a set-up unit that computes cos(K phi); use setup exact");
    const ref::LineSetup s = patent_setup(line.setup, arith);
    const long long k = k_, loads = std::min<long long>(s.pixels, 2 * k);
    std::vector<std::array<ref::code_t, 3>> taps(static_cast<std::size_t>(2 * k));
    for (long long t = 0; t < loads; ++t) {
        taps[static_cast<std::size_t>(t)] = t == 0 ? s.n0 : t == 1 ? s.n1 : reload_normal(line, t, arith);
        metrics.add(t, taps[static_cast<std::size_t>(t)], false);
    }
    const ref::code_t cos_code = lookahead_cos_code(s.phi, k_, arith);
    if (ref::narrow_step_exact(arith))
        interleaved_loop(taps, cos_code, k, s.pixels, arith, metrics, ref::slice_step_narrow);
    else interleaved_loop(taps, cos_code, k, s.pixels, arith, metrics, ref::slice_step);
}

// Sub-sequence r (pixels r, r + K, ...) is the patent's recurrence with step angle K phi from the
// loaded N(r), N(r + K): its ideal A' cos(j K phi) + B' sin(j K phi) is a unit vector obeying the
// exact recurrence with cos(K phi). So the patent bound applies per sub-sequence with K phi for
// phi and ceil(m / K) pixels for m (the longest sub-sequence of an m-pixel line), and the bound
// of the interleaved line is their maximum (docs/error-bound.md, "Look-ahead forms").
std::optional<ErrorBound> LookaheadForm::error_bound(const ref::ArithConfig& arith, const BoundDomain& domain) const {
    constexpr double pi = 3.14159265358979323846;
    const double k = k_;
    // A line with a recurrence step has m >= 2K + 1 pixels, so phi = psi / (m - 1) <= psi_max / 2K:
    // K phi < 90 degrees, and on lines with more phi every pixel is loaded.
    const double stepping_phi_max = round_up(round_up(round_up(domain.psi.hi_deg * pi / 180) / (2 * k)));
    const auto terms = interval_terms(
        name() + " cos C=" + std::to_string(arith.cos_width), domain, domain.pixels,
        [&](const PhiInterval& phi) {
            if ((phi.span + k_ - 1) / k_ <= 2 || phi.lo > stepping_phi_max)
                return RecurrenceErrorModel{};  // loads only
            return patent_coefficient_model(arith, round_down(k * phi.lo),
                                            round_up(k * std::min(phi.hi, stepping_phi_max)), domain.setup_error_lsb);
        },
        k_);
    const double lsb = arith.lsb(), root3 = std::sqrt(3.0);
    ErrorBound bound =
        bound_over_terms(*terms, root3 * lsb * domain.setup_error_lsb, root3 * lsb * patent_step_error_lsb(arith));
    if (!(bound.normal < 1 - lsb)) bound.normal = std::numeric_limits<double>::infinity();  // no register wraps
    return bound;
}

}  // namespace normgen::explore
