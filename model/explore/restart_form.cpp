#include <normgen/explore/restart_form.hpp>

#include <normgen/explore/patent_form.hpp>

namespace normgen::explore {

// The datapath is the patent's; its reloads are the external unit's (setup_needs).
Cost RestartForm::cost(const ref::ArithConfig& arith, long long pixels) const {
    Cost c = PatentForm().cost(arith, pixels);
    c.setup_normals = 2 * ((pixels + period_ - 1) / period_);
    return c;
}

std::optional<SetupNeeds> RestartForm::setup_needs(const ref::ArithConfig& arith, const BoundDomain& domain) const {
    SetupNeeds needs = recurrence_setup_needs(*this, arith, domain);
    needs.normals_per_line = 2 * ((domain.pixels + period_ - 1) / period_);
    return needs;
}

void RestartForm::run(const LineInput& line, const ref::ArithConfig& arith, LineMetrics& metrics) const {
    // The first segment is the patent's own set-up, so K >= n gives the patent form exactly.
    const ref::LineSetup s = patent_setup(line.setup, arith);
    for (long long start = 0; start < s.pixels; start += period_) {
        const auto n0 = start == 0 ? s.n0 : reload_normal(line, start, arith);
        metrics.add(start, n0, false);
        if (start + 1 >= s.pixels) break;
        const auto n1 = start == 0 ? s.n1 : reload_normal(line, start + 1, arith);
        metrics.add(start + 1, n1, false);
        run_recurrence(n0, n1, s.cos_code, start + 1, std::min(start + period_, s.pixels), arith, metrics);
    }
}

// Each segment restarts from loaded normals: the patent's bound over at most K pixels of each
// line, with phi still psi / (m - 1).
std::optional<ErrorBound> RestartForm::error_bound(const ref::ArithConfig& arith, const BoundDomain& domain) const {
    return patent_recurrence_bound(arith, domain, period_);
}

}  // namespace normgen::explore
