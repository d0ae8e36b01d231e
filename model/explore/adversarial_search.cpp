#include <normgen/explore/adversarial_search.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <random>

#include <normgen/explore/sweep_grid.hpp>
#include <normgen/explore/worker_pool.hpp>

namespace normgen::explore {

namespace {
constexpr double radians_per_degree = 3.14159265358979323846 / 180.0;

ref::Vec3 unit(ref::Vec3 v) { return (1.0 / ref::norm(v)) * v; }

// A unit vector orthogonal to `a`.
ref::Vec3 orthogonal(ref::Vec3 a) {
    const ref::Vec3 guide = std::fabs(a.x) < 0.6 ? ref::Vec3{1, 0, 0} : ref::Vec3{0, 1, 0};
    return unit(guide - ref::dot(guide, a) * a);
}

struct Plane {
    ref::Vec3 start, axis;  // orthonormal: the line of angle psi ends at cos psi start + sin psi axis
};

std::vector<Plane> search_planes() {
    const ref::Vec3 sweep_start = psi_line_start();
    const ref::Vec3 sweep_axis = unit(psi_line_end(90) - ref::dot(psi_line_end(90), sweep_start) * sweep_start);
    const ref::Vec3 diagonal = unit({1, 1, 1});
    // The diagonal first: all three components round alike there, the worst case of the bound,
    // so a search that stops at the first break ends soonest.
    return {{diagonal, unit({1, -1, 0})}, {sweep_start, sweep_axis}, {unit({0, 0.6, 0.8}), unit({1, 0, 0})},
            {{1, 0, 0}, {0, 1, 0}},       {{0, 1, 0}, {0, 0, 1}},    {{0, 0, 1}, {1, 0, 0}}};
}

// Angles, degrees: fine where the patent's error peaks (small psi), coarser above.
std::vector<double> dense_angles(PsiRange psi, double density) {
    struct Band {
        double end, step;
    };
    const Band bands[] = {{3, 0.01}, {10, 0.02}, {60, 0.1}, {180, 0.25}};
    std::vector<double> angles;
    if (psi.lo_deg <= 0) angles.push_back(0);
    double a = 0;
    for (const Band& b : bands) {
        const double step = b.step / density;
        while (a + step <= b.end + 1e-9) {
            a += step;
            if (a >= psi.lo_deg && a <= psi.hi_deg) angles.push_back(a);
        }
    }
    if (angles.empty() || angles.back() < psi.hi_deg) angles.push_back(psi.hi_deg);
    return angles;
}

// Rotates `v` by `angle` towards `direction` (orthogonal to v).
ref::Vec3 turn(ref::Vec3 v, ref::Vec3 direction, double angle) {
    return unit(std::cos(angle) * v + std::sin(angle) * direction);
}

// The same lines, coarse to fine: every 1024th first, then the ones between, and so on, so that a
// search stopping at the first break samples every angle band early.
std::vector<TestLine> coarse_to_fine(const std::vector<TestLine>& lines) {
    std::vector<TestLine> ordered;
    ordered.reserve(lines.size());
    std::vector<bool> taken(lines.size(), false);
    for (std::size_t stride = 1024; stride >= 1; stride /= 2)
        for (std::size_t i = 0; i < lines.size(); i += stride)
            if (!taken[i]) {
                taken[i] = true;
                ordered.push_back(lines[i]);
            }
    return ordered;
}

void merge_into(SearchResult& total, const SearchResult& part, const SearchTarget& target) {
    if (part.lines_tried == 0) return;
    if (total.lines_tried == 0 || target.badness(part.worst) > target.badness(total.worst)) total.worst = part.worst;
    total.lines_tried += part.lines_tried;
    total.broken |= part.broken;
}

double angle_between(const TestLine& l) { return ref::angle_degrees(l.na, l.nb); }
bool in_range(const TestLine& l, PsiRange psi) {
    const double a = angle_between(l);
    return a >= psi.lo_deg && a <= psi.hi_deg;
}

ref::Vec3 random_unit(std::mt19937_64& rng) {
    std::normal_distribution<double> gauss;
    for (;;) {
        const ref::Vec3 g{gauss(rng), gauss(rng), gauss(rng)};
        if (ref::norm(g) >= 1e-6) return unit(g);
    }
}

// A random unit direction orthogonal to `a`.
ref::Vec3 random_tangent(ref::Vec3 a, std::mt19937_64& rng) {
    std::uniform_real_distribution<double> uniform(0, 1);
    const ref::Vec3 u = orthogonal(a), v = unit(ref::cross(a, u));
    const double spin = 2 * 3.14159265358979323846 * uniform(rng);
    return std::cos(spin) * u + std::sin(spin) * v;
}

// Lines of m pixels at psi = (m - 1) phi for phi at the ends and the middle of the intervals
// where the configuration's bound peaks, m the longest span there and one less, in the search's
// planes and a few random ones.
std::vector<TestLine> probe_lines(const SearchOptions& o, long long pixels) {
    std::vector<TestLine> lines;
    std::mt19937_64 rng(o.seed ^ 0x9e3779b97f4a7c15ULL);
    std::vector<Plane> planes = search_planes();
    for (int k = 0; k < 10; ++k) {
        const ref::Vec3 start = random_unit(rng);
        planes.push_back({start, random_tangent(start, rng)});
    }
    const long long shortest = o.min_pixels > 0 ? o.min_pixels : pixels;
    for (const ErrorBound& b : o.probes) {
        if (b.span < 3) continue;
        for (const double phi : {b.phi_lo, (b.phi_lo + b.phi_hi) / 2, b.phi_hi})
            for (const long long m : {b.span, b.span - 1}) {
                if (m < shortest || m > pixels) continue;
                const double psi = std::min(o.psi.hi_deg, static_cast<double>(m - 1) * phi / radians_per_degree);
                if (psi < o.psi.lo_deg) continue;
                for (const Plane& p : planes)
                    lines.push_back({p.start, turn(p.start, p.axis, psi * radians_per_degree), m});
            }
    }
    return lines;
}

// Lines whose span puts cos phi (cos K phi for lookahead:K) next to a boundary between register
// 13's codes near 1 (where a coarse coefficient stops rounding to 1, or jumps one code): for a set
// of angles, the lengths m at which cos(K psi / (m - 1)) crosses the boundary, and their neighbours.
std::vector<TestLine> code_transition_lines(const SearchOptions& o, const ref::ArithConfig& arith, long long pixels) {
    std::vector<TestLine> lines;
    if (o.min_pixels <= 0 || o.min_pixels >= pixels) return lines;
    const double lsb = std::ldexp(1.0, -arith.cos_frac_bits());
    const std::vector<Plane> planes = search_planes();
    for (const double psi : dense_angles(o.psi, 1.0 / 32)) {
        if (psi <= 0) continue;
        for (int j = 0; j < 6; ++j) {
            const double boundary = 1 - (j + 0.5) * lsb;
            if (boundary <= 0) break;
            const double m_star = 1 + o.coefficient_multiple * psi * radians_per_degree / std::acos(boundary);
            for (const double m_real : {std::floor(m_star), std::floor(m_star) + 1}) {
                if (!(m_real >= static_cast<double>(o.min_pixels) && m_real <= static_cast<double>(pixels))) continue;
                for (int p = 0; p < 2; ++p)
                    lines.push_back({planes[p].start, turn(planes[p].start, planes[p].axis, psi * radians_per_degree),
                                     static_cast<long long>(m_real)});
            }
        }
    }
    return lines;
}

// Every other line at a log-uniform random length of the domain, the rest at n.
void random_lengths(std::vector<TestLine>& lines, long long min_pixels, long long pixels, std::uint64_t seed) {
    if (min_pixels <= 0 || min_pixels >= pixels) return;
    std::mt19937_64 rng(seed * 31 + 17);
    std::uniform_real_distribution<double> uniform(std::log(static_cast<double>(min_pixels)),
                                                   std::log(static_cast<double>(pixels) + 1));
    for (std::size_t i = 1; i < lines.size(); i += 2)
        lines[i].pixels = std::clamp(static_cast<long long>(std::exp(uniform(rng))), min_pixels, pixels);
}

// Coordinate search over the four tangent directions of N_A and N_B, with a few random moves per
// round (the error landscape is rough: rounding patterns change with every LSB).
LineError local_search(const Form& form, const ref::ArithConfig& arith, long long pixels, LineError best,
                       const SearchOptions& options, std::uint64_t seed, long long& evaluations) {
    const long long shortest = options.min_pixels > 0 ? options.min_pixels : pixels;
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> gauss;
    double step = std::max(1e-4, 0.05 * best.psi_deg * radians_per_degree);
    int left = options.local_evaluations;
    auto try_line = [&](const TestLine& candidate) {
        if (left <= 0 || !in_range(candidate, options.psi)) return false;
        --left;
        ++evaluations;
        const LineError e = measure_line(form, arith, candidate);
        if (options.target.badness(e) <= options.target.badness(best)) return false;
        best = e;
        return true;
    };
    while (left > 0 && step > 1e-10) {
        bool improved = false;
        const ref::Vec3 a_u = orthogonal(best.line.na), a_v = unit(ref::cross(best.line.na, a_u));
        const ref::Vec3 b_u = orthogonal(best.line.nb), b_v = unit(ref::cross(best.line.nb, b_u));
        for (const double sign : {1.0, -1.0}) {
            const TestLine base = best.line;
            improved |= try_line({turn(base.na, a_u, sign * step), base.nb, base.pixels});
            improved |= try_line({turn(base.na, a_v, sign * step), base.nb, base.pixels});
            improved |= try_line({base.na, turn(base.nb, b_u, sign * step), base.pixels});
            improved |= try_line({base.na, turn(base.nb, b_v, sign * step), base.pixels});
            // The span's length, where the domain has more than one.
            const long long length = base.pixels + static_cast<long long>(sign) * std::max(1LL, base.pixels / 64);
            if (shortest < pixels && length >= shortest && length <= pixels)
                improved |= try_line({base.na, base.nb, length});
        }
        for (int k = 0; k < 4; ++k) {
            const TestLine base = best.line;
            const double s = step * std::fabs(gauss(rng));
            improved |= try_line({turn(base.na, unit(gauss(rng) * a_u + gauss(rng) * a_v), s),
                                  turn(base.nb, unit(gauss(rng) * b_u + gauss(rng) * b_v), s), base.pixels});
        }
        if (!improved) step /= 2;
    }
    return best;
}
}  // namespace

double SearchTarget::badness(const LineError& e) const {
    const bool by_shade = std::isfinite(shade8), by_angle = std::isfinite(degrees);
    if (!by_shade && !by_angle) return e.shade8;
    return std::max(by_shade ? e.shade8 / shade8 : 0.0, by_angle ? e.degrees / degrees : 0.0);
}

LineError measure_line(const Form& form, const ref::ArithConfig& arith, const TestLine& line) {
    const ref::LineSetup setup = patent_setup(line.na, line.nb, line.pixels, ref::ArithConfig{});
    const IdealLine ideal(setup);
    LineMetrics metrics(ideal, arith.frac_bits(), 0.5);
    form.run({setup, ideal}, arith, metrics);
    const LineSummary s = metrics.summary();
    return {line, setup.psi / radians_per_degree, s.max_err_shade8_lsb, s.max_angle_deg};
}

LineError measure_line(const Form& form, const ref::ArithConfig& arith, long long pixels, const TestLine& line) {
    return measure_line(form, arith, TestLine{line.na, line.nb, pixels});
}

std::vector<TestLine> dense_lines(PsiRange psi, long long pixels, double density) {
    std::vector<TestLine> lines;
    const std::vector<double> angles = dense_angles(psi, density);
    for (const Plane& p : search_planes())
        for (const double a : angles) {
            const double r = a * radians_per_degree;
            lines.push_back({p.start, std::cos(r) * p.start + std::sin(r) * p.axis, pixels});
        }
    return lines;
}

std::vector<TestLine> random_small_psi_lines(long long count, std::uint64_t seed, PsiRange psi, long long pixels) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> uniform(0, 1);
    const double hi = std::min(psi.hi_deg, std::max(psi.lo_deg, 10.0));
    std::vector<TestLine> lines;
    while (static_cast<long long>(lines.size()) < count) {
        const ref::Vec3 na = random_unit(rng);
        const double x = uniform(rng);
        const double angle = psi.lo_deg + (hi - psi.lo_deg) * x * x;  // denser towards the small end
        lines.push_back({na, turn(na, random_tangent(na, rng), angle * radians_per_degree), pixels});
    }
    return lines;
}

std::vector<long long> short_spans(long long min_pixels, long long pixels) {
    std::vector<long long> spans;
    for (long long m = std::max(3LL, min_pixels); m < pixels; m = m < 8 ? m + 1 : 2 * m) spans.push_back(m);
    return spans;
}

SearchResult worst_of(const Form& form, const ref::ArithConfig& arith, const std::vector<TestLine>& lines,
                      const SearchOptions& options) {
    // The same answer on any number of threads: the lines are taken in order up to the first that
    // breaks (stop_at_break) or to the last, and reduced in that order, so which thread measured a
    // line, and what it measured past the first break, changes nothing.
    constexpr std::size_t none = std::numeric_limits<std::size_t>::max();
    std::vector<LineError> errors(lines.size());
    std::atomic<std::size_t> next{0}, first_break{none};
    std::atomic<bool> stop{false};  // an exception in one worker stops the others
    auto work = [&] {
        for (std::size_t i; !stop && (i = next++) < lines.size() && i <= first_break;) {
            errors[i] = measure_line(form, arith, lines[i]);
            if (!options.stop_at_break || !options.target.broken_by(errors[i])) continue;
            for (std::size_t seen = first_break; i < seen && !first_break.compare_exchange_weak(seen, i);) {}
        }
    };
    const int threads = std::max(1, std::min<int>(options.threads, static_cast<int>(lines.size())));
    run_workers(threads, work, &stop);
    SearchResult result;
    const std::size_t end = first_break == none ? lines.size() : first_break + 1;
    for (std::size_t i = 0; i < end; ++i) {
        const LineError& e = errors[i];
        if (i == 0 || options.target.badness(e) > options.target.badness(result.worst)) result.worst = e;
        result.broken |= options.target.broken_by(e);
    }
    result.lines_tried = static_cast<long long>(end);
    return result;
}

std::vector<TestLine> search_lines(const ref::ArithConfig& arith, long long pixels, const SearchOptions& options) {
    // Targeted lines first: few, and where a break is likeliest.
    std::vector<TestLine> lines = probe_lines(options, pixels);
    const std::vector<TestLine> transitions = code_transition_lines(options, arith, pixels);
    lines.insert(lines.end(), transitions.begin(), transitions.end());
    std::vector<TestLine> dense = dense_lines(options.psi, pixels, options.density);
    if (options.min_pixels > 0)
        for (const long long m : short_spans(options.min_pixels, pixels)) {
            const std::vector<TestLine> shorter = dense_lines(options.psi, m, options.density / 8);
            dense.insert(dense.end(), shorter.begin(), shorter.end());
        }
    if (options.stop_at_break) dense = coarse_to_fine(dense);
    lines.insert(lines.end(), dense.begin(), dense.end());
    std::vector<TestLine> random = random_small_psi_lines(options.random_pairs, options.seed, options.psi, pixels);
    random_lengths(random, options.min_pixels, pixels, options.seed);
    lines.insert(lines.end(), random.begin(), random.end());
    return lines;
}

SearchResult adversarial_search(const Form& form, const ref::ArithConfig& arith, long long pixels,
                                const SearchOptions& options) {
    SearchResult total;
    auto merge = [&](const SearchResult& r) {
        merge_into(total, r, options.target);
        return options.stop_at_break && total.broken;
    };
    SearchOptions own = options;
    own.coefficient_multiple = form.coefficient_angle_multiple();
    if (merge(worst_of(form, arith, search_lines(arith, pixels, own), options))) return total;

    if (options.local_starts <= 0 || total.lines_tried == 0) return total;
    // Local search from the worst line so far and from the worst lines of a few angle bands.
    std::vector<LineError> starts{total.worst};
    const std::vector<TestLine> bands = dense_lines(options.psi, pixels, std::min(0.25, options.density));
    for (int k = 1; k < options.local_starts && !bands.empty(); ++k) {
        const std::size_t begin =
            bands.size() * static_cast<std::size_t>(k - 1) / static_cast<std::size_t>(options.local_starts);
        const std::size_t end =
            bands.size() * static_cast<std::size_t>(k) / static_cast<std::size_t>(options.local_starts);
        const std::vector<TestLine> band(bands.begin() + static_cast<long>(begin),
                                         bands.begin() + static_cast<long>(end));
        SearchOptions quiet = options;
        quiet.stop_at_break = false;
        quiet.threads = 1;
        const SearchResult r = worst_of(form, arith, band, quiet);
        merge_into(total, r, options.target);
        starts.push_back(r.worst);
    }
    std::vector<LineError> found(starts.size());
    std::vector<long long> evaluations(starts.size(), 0);
    std::atomic<std::size_t> next{0};
    auto work = [&] {
        for (std::size_t i; (i = next++) < starts.size();)
            found[i] =
                local_search(form, arith, pixels, starts[i], options, options.seed + 7919 * (i + 1), evaluations[i]);
    };
    run_workers(std::min<int>(options.threads, static_cast<int>(starts.size())), work);
    for (std::size_t i = 0; i < found.size(); ++i) {
        SearchResult r;
        r.worst = found[i];
        r.broken = options.target.broken_by(found[i]);
        r.lines_tried = evaluations[i];
        merge(r);
    }
    return total;
}

}  // namespace normgen::explore
