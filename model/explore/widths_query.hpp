#pragma once
// The rows of `normgen widths` for several forms, pixel counts and targets: per (form, n) the
// candidates once, the patent's cheapest certified answer at the same n and target (the reference
// of the cost share), then both answers per target. The CLI's session and the Python module call it.
#include <cstdint>
#include <functional>
#include <vector>

#include <normgen/explore/form_registry.hpp>
#include <normgen/explore/width_chooser.hpp>
#include <normgen/explore/widths_csv.hpp>

namespace normgen::explore {

// The search tries about 3e4 lines of up to n pixels per configuration it searches in full.
constexpr long long max_widths_pixels = 16384;
// The work cap, like sweep's grid cap: the sum of n over the pixel counts times the forms and
// targets (every form at n = 16384 four times over, or 3..16384 refused at once rather than run for days).
constexpr long long max_widths_work = 1LL << 20;

struct WidthsQuery {
    std::vector<const Form*> forms;
    std::vector<long long> pixels;
    std::vector<WidthTarget> targets;
    long long min_pixels = 3;  // every span min_pixels .. n
    PsiRange psi;
    double setup_error_lsb = 0.5;
    int threads = 1;
    std::uint64_t seed = 1;
    Objective objective = Objective::area;  // how the answers are ranked (the patent's reference too)
};

struct WidthsSteps {
    std::function<void(const Form& form, long long pixels)> begin;  // before each (form, n); may throw to stop
    std::function<void(const WidthsRow& row)> row;                  // each row, in CSV order
    std::function<void()> end;                                      // after each (form, n)
};

void widths_rows(const WidthsQuery& query, const WidthsSteps& steps);

}  // namespace normgen::explore
