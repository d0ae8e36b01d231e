#include <normgen/explore/sweep_grid.hpp>

#include <random>

#include <normgen/ref/input_error.hpp>

namespace normgen::explore {

namespace {
constexpr double radians_per_degree = 3.14159265358979323846 / 180.0;

ref::Vec3 unit(ref::Vec3 v) { return (1.0 / ref::norm(v)) * v; }

ref::Vec3 psi_line_axis() {
    const ref::Vec3 a = psi_line_start(), guide{0.7, 0.6, 0.1};
    return unit(guide - ref::dot(guide, a) * a);
}
}  // namespace

ref::Vec3 psi_line_start() { return unit({0.2, -0.3, 0.9}); }

ref::Vec3 psi_line_end(double psi_deg) {
    const double psi = psi_deg * radians_per_degree;
    return std::cos(psi) * psi_line_start() + std::sin(psi) * psi_line_axis();
}

std::pair<ref::Vec3, ref::Vec3> random_pair(std::uint64_t pair_seed) {
    std::mt19937_64 rng(pair_seed);
    std::normal_distribution<double> gauss;
    while (true) {
        const ref::Vec3 a{gauss(rng), gauss(rng), gauss(rng)}, b{gauss(rng), gauss(rng), gauss(rng)};
        if (ref::norm(a) < 1e-6 || ref::norm(b) < 1e-6) continue;
        const ref::Vec3 ua = unit(a), ub = unit(b);
        if (ref::angle_degrees(ua, ub) <= max_psi_deg) return {ua, ub};
    }
}

std::vector<LinePoint> make_lines(const SweepGrid& grid) {
    std::vector<LinePoint> lines;
    for (const long long n : grid.pixels) {
        if (!grid.file_lines.empty()) {
            for (const auto& [a, b] : grid.file_lines)
                lines.push_back({n, ref::angle_degrees(a, b), std::nullopt, a, b});
        } else if (grid.random_pairs > 0) {
            for (long long k = 0; k < grid.random_pairs; ++k) {
                const std::uint64_t seed = grid.seed + static_cast<std::uint64_t>(k);
                const auto [a, b] = random_pair(seed);
                lines.push_back({n, ref::angle_degrees(a, b), seed, a, b});
            }
        } else {
            for (const double psi : grid.psi_deg)
                lines.push_back({n, psi, std::nullopt, psi_line_start(), psi_line_end(psi)});
        }
    }
    return lines;
}

std::vector<ref::ArithConfig> form_configurations(const Form& form, const ConfigAxes& axes) {
    const std::vector<int> placeholder_cos{16}, placeholder_carry{1};
    const std::vector<ref::Rounding> placeholder_rounding{ref::Rounding::nearest};
    const auto& cos_widths = form.uses_cos_width() ? axes.cos_widths : placeholder_cos;
    const auto& roundings = form.uses_rounding() ? axes.roundings : placeholder_rounding;
    const auto& carry_ins = form.uses_carry_in() ? axes.carry_ins : placeholder_carry;
    std::vector<ref::ArithConfig> configs;
    for (const int w : axes.widths)
        for (const int c : cos_widths)
            for (const ref::Rounding r : roundings)
                for (const int cin : carry_ins) {
                    ref::ArithConfig a;
                    a.width = w;
                    a.cos_width = c;
                    a.rounding = r;
                    a.carry_in = cin;
                    a.validate();
                    configs.push_back(a);
                }
    return configs;
}

std::vector<FormPoint> make_form_points(const SweepGrid& grid) {
    std::vector<FormPoint> points;
    const ConfigAxes axes{grid.widths, grid.cos_widths, grid.roundings, grid.carry_ins};
    for (const auto& form : grid.forms)
        for (const ref::ArithConfig& arith : form_configurations(*form, axes)) points.push_back({form.get(), arith});
    return points;
}

long long count_lines(const SweepGrid& grid) {
    const std::size_t per_pixel_count = !grid.file_lines.empty() ? grid.file_lines.size()
                                        : grid.random_pairs > 0  ? static_cast<std::size_t>(grid.random_pairs)
                                                                 : grid.psi_deg.size();
    return static_cast<long long>(grid.pixels.size()) * static_cast<long long>(per_pixel_count);
}

long long count_grid_points(const SweepGrid& grid, const std::vector<FormPoint>& points) {
    const long double total = static_cast<long double>(count_lines(grid)) * static_cast<long double>(points.size());
    if (total > max_grid_points)
        throw FieldError({"widths", "cos_widths", "pixels", "psi_deg", "random_pairs", "lines"},
                         "narrow widths, cos_widths, pixels, psi_deg, random_pairs or lines: the grid has " +
                             std::to_string(static_cast<long long>(total)) + " points, more than " +
                             std::to_string(max_grid_points));
    return static_cast<long long>(total);
}

}  // namespace normgen::explore
