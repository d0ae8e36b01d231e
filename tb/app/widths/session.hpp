#pragma once
// `normgen widths` end to end: for each form, pixel count and target, the certified and the
// unbroken configuration (explore::choose_widths) for every span up to n; a table a person reads
// on standard output, the CSV into --csv FILE (or alone on standard output for --csv -);
// progress and the file written on standard error.
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <normgen/explore/form.hpp>
#include <normgen/explore/sweep_grid.hpp>
#include "app/common/named_file.hpp"
#include "app/common/threads.hpp"
#include <normgen/explore/width_chooser.hpp>
#include <normgen/explore/widths_query.hpp>

namespace normgen::tb {

struct WidthsRequest {
    std::vector<std::unique_ptr<explore::Form>> forms;
    std::vector<long long> pixels;
    std::vector<explore::WidthTarget> targets;  // one row pair per target
    long long min_pixels = 3;                   // every span min_pixels .. n
    double setup_error_lsb = 0.5;
    double psi_min_deg = 0, psi_max_deg = 0;
    int threads = 1;
    std::uint64_t seed = 1;
    bool progress = true;
    std::string command_line;  // for the CSV header
    std::optional<NamedFile> csv;
    bool csv_on_stdout = false;  // --csv -: standard output is the CSV alone, no table
    explore::Objective objective = explore::Objective::area;
};

// The options as widths/command.cpp binds them on CLI11.
// Its defaults and limits, the model's (explore/widths_query.hpp: the Python module has the same).
inline const std::string& default_forms = explore::default_widths_forms;
constexpr long long max_widths_pixels = explore::max_widths_pixels;
constexpr long long max_widths_work = explore::max_widths_work;

struct WidthsOptions {
    std::string pixels, forms = default_forms, csv;
    std::string target_shade8 = "0.5";  // lists
    std::string objective = "area";     // area, rate or area-per-rate
    std::optional<std::string> target_deg;
    long long min_pixels = 3;
    double setup_error_lsb = 0.5;
    double psi_min_deg = 0, psi_max_deg = explore::max_psi_deg;
    int threads = all_cores();
    long long seed = 1;
    bool no_progress = false;
};

// The request of widths' options: lists parsed, the psi range and the span lengths checked; `command_line`
// heads the CSV.
WidthsRequest widths_request(const WidthsOptions& request, const std::string& command_line);

// The table on `out` (and the CSV into --csv FILE), or the CSV alone on `out` for --csv -.
void widths_session(const WidthsRequest& request, std::ostream& out);

}  // namespace normgen::tb
