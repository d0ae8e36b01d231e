#pragma once
// `normgen widths`: for one form and pixel count, the cheapest configuration (by cost_ge; or the
// fastest, or the cheapest per rate) whose proven bound meets a target (certified) and the
// cheapest that the adversarial search cannot break (unbroken). Configurations span the form's own axes of the sweep: W and C in 6..48,
// both roundings, both carry-ins.
#include <optional>
#include <string>
#include <vector>

#include <normgen/explore/adversarial_search.hpp>
#include <normgen/explore/form.hpp>
#include <normgen/explore/setup_needs.hpp>

namespace normgen::explore {

struct WidthTarget {
    double shade8 = 0.5;
    std::optional<double> degrees;
    SearchTarget search_target() const;
    bool met_by(const ErrorBound& b) const;
};

struct Candidate {
    ref::ArithConfig arith;
    Cost cost;
    double cost_ge = 0;  // the datapath
    double total_cost_ge = 0;  // the datapath and its external unit: what "cheapest" ranks by
    std::optional<SetupNeeds> setup_needs;  // what the unit delivers (none: N_A, N_B passed through)
    std::optional<SetupUnitPrice> setup;  // the unit that delivers it
    BoundDomain domain;  // the bound's domain, with the unit's proven errors
    std::optional<ErrorBound> bound;
};

struct WidthAnswer {
    std::string kind;  // "certified" or "unbroken"
    std::optional<Candidate> choice;  // none: no configuration qualifies
    SearchResult search;  // the full search on the choice (or on the richest candidate)
    std::string note;
};

// What "best" means (--objective): the lowest total_cost_ge (area: the default), the most normals
// per second (rate), the lowest total_cost_ge per normal per second (area-per-rate); ties in area
// order. Rates from depth_model.hpp.
enum class Objective { area, rate, area_per_rate };
Objective parse_objective(const std::string& text);  // throws FieldError (objective)
std::string to_string(Objective objective);
// `all` (in area order, as candidates() returns it) in the objective's order; stable.
std::vector<Candidate> ordered_for(const std::vector<Candidate>& all, Objective objective);

struct WidthQuery {
    const Form* form = nullptr;
    BoundDomain domain;  // every span of min_pixels .. pixels, psi, the set-up's error
    WidthTarget target;
    Objective objective = Objective::area;  // which certified and unbroken candidate is the answer
    SearchOptions search;  // threads, seed, effort; psi and target are the query's
};

// Every configuration over the form's axes (unused axes hold the sweep's placeholders), each with
// the external unit that delivers its set-up within domain.setup_error_lsb (price_setup_unit) and
// its bound over the domain at the error that unit proves, in order of total_cost_ge, then
// register bits, W, C, rounding, carry-in; on `threads` threads.
std::vector<Candidate> candidates(const Form& form, const BoundDomain& domain, bool with_bounds, int threads = 1);

// The cheapest candidate whose bound meets the target (a pure scan over `all`).
std::optional<Candidate> cheapest_certified(const std::vector<Candidate>& all, const WidthTarget& target);

// Both answers. Throws std::logic_error if the search finds a line above a certified bound.
std::vector<WidthAnswer> choose_widths(const WidthQuery& query);
// The same over candidates(*query.form, query.domain, true, ...) in area order, computed once for
// several targets.
std::vector<WidthAnswer> choose_widths(const WidthQuery& query, const std::vector<Candidate>& all);

}  // namespace normgen::explore
