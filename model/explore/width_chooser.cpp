#include <normgen/explore/width_chooser.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include <normgen/explore/depth_model.hpp>
#include <normgen/explore/gate_cost.hpp>
#include <normgen/explore/sweep_grid.hpp>
#include <normgen/explore/worker_pool.hpp>
#include <normgen/ref/input_error.hpp>
#include <normgen/ref/setup_unit_bound.hpp>
#include <normgen/explore/setup_unit_cost.hpp>

namespace normgen::explore {

SearchTarget WidthTarget::search_target() const {
    SearchTarget t;
    t.shade8 = shade8;
    if (degrees) t.degrees = *degrees;
    return t;
}

bool WidthTarget::met_by(const ErrorBound& b) const {
    return b.shade8() <= shade8 && (!degrees || b.degrees() <= *degrees);
}

namespace {
// x rounded up to a multiple of 2^-5, or a power of two: the candidates of one C then share the
// bound's interval terms whatever their W's unit proves, and the bound stays above it.
double up_to_thirty_seconds(double x) { return std::ceil(x * 32) / 32; }
double up_to_power_of_two(double x) { return x > 0 ? std::exp2(std::ceil(std::log2(x))) : 0; }

// The unit that delivers `needs` and the domain the bound then covers: the unit's proven error per
// code, and for k where it is relative and how far off it is below.
std::pair<std::optional<SetupUnitPrice>, BoundDomain> priced_domain(const std::optional<SetupNeeds>& needs,
                                                                    const BoundDomain& domain) {
    if (!needs) return {std::nullopt, domain};
    const SetupUnitPrice price = price_setup_unit(*needs);
    BoundDomain d = domain;
    d.setup_error_lsb = up_to_thirty_seconds(price.error_lsb);
    if (needs->coef_is_k) {
        // Every phi of a line is below pi: a unit that never reaches relative k is bounded absolutely there.
        d.k_phi_min_rad = std::min(up_to_power_of_two(price.k_phi_min_rad), 3.14159265358979323846);
        if (!(d.k_phi_min_rad >= 0)) d.k_phi_min_rad = 3.14159265358979323846;
        const ref::SetupUnitWidths widths{
            price.frac_bits, price.iterations,
            needs->counter_bits > 0 ? needs->counter_bits : counter_bits_for(needs->pixels)};
        d.k_abs_error = up_to_power_of_two(ref::setup_unit_k_abs_error(widths, needs->psi_max_rad, d.k_phi_min_rad));
    }
    return {price, d};
}
}  // namespace

std::vector<Candidate> candidates(const Form& form, const BoundDomain& domain, bool with_bounds, int threads) {
    std::vector<Candidate> all;
    ConfigAxes axes{{}, {}, {ref::Rounding::truncate, ref::Rounding::nearest}, {0, 1}};
    for (int b = ref::min_width; b <= ref::max_width; ++b) axes.widths.push_back(b);
    axes.cos_widths = axes.widths;
    std::vector<int> cos_widths;  // the candidates' C, each once
    for (const ref::ArithConfig& arith : form_configurations(form, axes)) {
        Candidate k;
        k.arith = arith;
        k.cost = form.cost(k.arith, domain.pixels);
        k.cost_ge = cost_ge(k.cost);
        k.total_cost_ge = k.cost_ge;
        all.push_back(k);
        if (std::find(cos_widths.begin(), cos_widths.end(), arith.cos_width) == cos_widths.end())
            cos_widths.push_back(arith.cos_width);
    }
    // One C at a time per thread: the candidates of one C share the unit's price per W and the
    // bound's interval terms.
    std::atomic<std::size_t> next{0};
    run_workers(threads, [&] {
        for (std::size_t i; (i = next++) < cos_widths.size();) {
            std::map<int, std::pair<std::optional<SetupUnitPrice>, BoundDomain>> by_width;
            for (Candidate& k : all) {
                if (k.arith.cos_width != cos_widths[i]) continue;
                k.setup_needs = form.setup_needs(k.arith, domain);
                auto it = by_width.find(k.arith.width);
                if (it == by_width.end())
                    it = by_width.emplace(k.arith.width, priced_domain(k.setup_needs, domain)).first;
                k.setup = it->second.first;
                k.domain = it->second.second;
                if (k.setup) k.total_cost_ge += k.setup->cost_ge;
                if (with_bounds) k.bound = form.error_bound(k.arith, k.domain);
            }
        }
    });
    auto key = [](const Candidate& k) {
        return std::make_tuple(k.total_cost_ge, k.cost.register_bits, k.arith.width, k.arith.cos_width,
                               static_cast<int>(k.arith.rounding), -k.arith.carry_in);
    };
    std::sort(all.begin(), all.end(), [&](const Candidate& a, const Candidate& b) { return key(a) < key(b); });
    return all;
}

std::optional<Candidate> cheapest_certified(const std::vector<Candidate>& all, const WidthTarget& target) {
    for (const Candidate& k : all)
        if (k.bound && target.met_by(*k.bound)) return k;
    return std::nullopt;
}

Objective parse_objective(const std::string& text) {
    if (text == "area") return Objective::area;
    if (text == "rate") return Objective::rate;
    if (text == "area-per-rate") return Objective::area_per_rate;
    throw FieldError({"objective"}, "objective: '" + text + "' is not one of area, rate, area-per-rate");
}

std::string to_string(Objective objective) {
    switch (objective) {
        case Objective::rate: return "rate";
        case Objective::area_per_rate: return "area-per-rate";
        case Objective::area: break;
    }
    return "area";
}

namespace {
// The objective's figure of a candidate, lower is better.
double figure(const Candidate& k, Objective objective) {
    const double rate = throughput(k.cost).normals_per_s;
    if (objective == Objective::rate) return -rate;
    if (objective == Objective::area_per_rate) return k.total_cost_ge / rate;
    return k.total_cost_ge;
}

// k comes after `answer` in the objective's order by its figure alone (ties are not after).
bool ranks_after(const Candidate& k, const Candidate& answer, Objective objective) {
    if (objective == Objective::area) return k.total_cost_ge > answer.total_cost_ge;
    return figure(k, objective) > figure(answer, objective);
}
}  // namespace

std::vector<Candidate> ordered_for(const std::vector<Candidate>& all, Objective objective) {
    std::vector<Candidate> ordered = all;
    if (objective != Objective::area)
        std::stable_sort(ordered.begin(), ordered.end(), [&](const Candidate& a, const Candidate& b) {
            return figure(a, objective) < figure(b, objective);
        });
    return ordered;
}

namespace {
std::string describe(const Candidate& k) {
    std::ostringstream s;
    s << "W=" << k.arith.width << " C=" << k.arith.cos_width << ' ' << ref::to_string(k.arith.rounding)
      << " cin=" << k.arith.carry_in;
    return s.str();
}

// Lines that broke earlier candidates, tried first on each new one (the last breaker first).
// Only lines the search itself found, so the chooser answers as a scan of every candidate
// through the full search would.
class BreakerPool {
public:
    bool breaks(const Form& form, const Candidate& k, const SearchTarget& target) {
        for (std::size_t i = 0; i < lines_.size(); ++i)
            if (target.broken_by(measure_line(form, k.arith, lines_[i]))) {
                std::rotate(lines_.begin(), lines_.begin() + static_cast<long>(i),
                            lines_.begin() + static_cast<long>(i) + 1);
                return true;
            }
        return false;
    }
    void add(const TestLine& line) { lines_.insert(lines_.begin(), line); }

private:
    std::vector<TestLine> lines_;
};
}  // namespace

std::vector<WidthAnswer> choose_widths(const WidthQuery& q) {
    return choose_widths(q, candidates(*q.form, q.domain, true, q.search.threads));
}

std::vector<WidthAnswer> choose_widths(const WidthQuery& q, const std::vector<Candidate>& by_area) {
    const std::vector<Candidate> reordered =
        q.objective == Objective::area ? std::vector<Candidate>{} : ordered_for(by_area, q.objective);
    const std::vector<Candidate>& all = q.objective == Objective::area ? by_area : reordered;
    const Form& form = *q.form;
    const long long pixels = q.domain.pixels;
    SearchOptions full = q.search;
    full.psi = q.domain.psi;
    full.min_pixels = q.domain.min_pixels;
    full.target = q.target.search_target();
    full.stop_at_break = false;
    SearchOptions breaking = full;
    breaking.stop_at_break = true;

    WidthAnswer certified{"certified", cheapest_certified(all, q.target), {}, ""};
    if (certified.choice && certified.choice->bound) {  // a certified choice has its bound
        SearchOptions own = full;
        own.probes = {*certified.choice->bound};
        certified.search = adversarial_search(form, certified.choice->arith, pixels, own);
        const ErrorBound& b = *certified.choice->bound;
        if (certified.search.worst.shade8 > b.shade8() || certified.search.worst.degrees > b.degrees())
            throw std::logic_error("the search found " + std::to_string(certified.search.worst.shade8) +
                                   " shade LSB above the bound " + std::to_string(b.shade8()) + " of " + form.name() +
                                   " " + describe(*certified.choice) + ": the bound is wrong");
    } else {
        const bool any_bound =
            std::any_of(all.begin(), all.end(), [](const Candidate& k) { return k.bound.has_value(); });
        certified.note =
            any_bound ? "no configuration up to W=C=48 has a bound within the target" : "no proven bound for this form";
    }

    // Unbroken: the cheapest candidate (never ranked after the certified one) that survives the
    // pool of known breakers and then the full search.
    WidthAnswer unbroken{"unbroken", std::nullopt, {}, ""};
    BreakerPool pool;
    const SearchTarget target = q.target.search_target();
    for (const Candidate& k : all) {
        if (certified.choice && ranks_after(k, *certified.choice, q.objective)) break;
        if (pool.breaks(form, k, target)) continue;
        if (certified.choice && k.arith.width == certified.choice->arith.width &&
            k.arith.cos_width == certified.choice->arith.cos_width &&
            k.arith.rounding == certified.choice->arith.rounding &&
            k.arith.carry_in == certified.choice->arith.carry_in) {
            unbroken.choice = k;
            unbroken.search = certified.search;
            break;
        }
        SearchOptions own = breaking;
        if (k.bound && std::isfinite(k.bound->normal)) own.probes = {*k.bound};
        const SearchResult r = adversarial_search(form, k.arith, pixels, own);
        if (r.broken) {
            pool.add(r.worst.line);
            continue;
        }
        unbroken.choice = k;
        unbroken.search = r;
        break;
    }
    for (WidthAnswer* a : {&certified, &unbroken})
        if (a->choice && !form.setup_assumption().empty()) a->note = form.setup_assumption();
    if (!unbroken.choice) {
        unbroken.note = "every configuration up to W=C=48 is broken; worst line shown for the richest one";
        unbroken.search = adversarial_search(form, all.back().arith, pixels, full);
        // An error that 8 more bits leave as it was is not rounding: it is the form's own error
        // against slerp on that line, which no width removes.
        const LineError& worst = unbroken.search.worst;
        ref::ArithConfig narrower = all.back().arith;
        narrower.width -= 8;
        narrower.cos_width -= 8;
        const LineError same_line = measure_line(form, narrower, worst.line);
        if (worst.shade8 > 0 && std::fabs(same_line.shade8 - worst.shade8) <= 0.01 * worst.shade8) {
            std::ostringstream s;
            s << std::setprecision(3)
              << "every configuration up to W=C=48 is broken by the form itself: its worst line (" << worst.shade8
              << " shade LSB at psi " << std::fixed << std::setprecision(1) << worst.psi_deg
              << " deg) is off by as much 8 bits narrower, "
              << "the form's own error against slerp, not a width problem (narrow the spans' angle with --psi-max-deg)";
            unbroken.note = s.str();
        }
    }
    return {certified, unbroken};
}

}  // namespace normgen::explore
