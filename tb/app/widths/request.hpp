#pragma once
// What `normgen widths` asks, from its options (declared once in request.cpp, bound to WidthsOptions):
// the forms, span lengths, targets and search domain, checked; the query and the CSV header keys it
// gives. SystemC-free: the Python module's normgen.widths reads its keywords through the same code.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/common/command_line.hpp"
#include "app/common/named_file.hpp"
#include <normgen/explore/form.hpp>
#include <normgen/explore/width_chooser.hpp>
#include <normgen/explore/widths_csv.hpp>
#include <normgen/explore/widths_query.hpp>

namespace normgen::tb {

struct WidthsOptions {
    std::optional<std::string> pixels, target_shade8, target_deg, forms, objective;
    std::optional<long long> min_pixels, threads, seed;
    std::optional<double> setup_error_lsb, psi_min_deg, psi_max_deg;
    // The command's outputs (not the Python module's).
    std::optional<std::string> csv;
    bool no_progress = false;
};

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

// The request of widths' options: lists parsed, the psi range and the span lengths checked; `command_line`
// heads the CSV.
WidthsRequest widths_request(const WidthsOptions& options, const std::string& command_line);

// The search the request asks for (its forms stay the request's).
explore::WidthsQuery widths_query(const WidthsRequest& request);
// The CSV's header keys (docs/exploration.md).
explore::HeaderKeys widths_header(const WidthsRequest& request);

}  // namespace normgen::tb

namespace normgen::cli {

// Every option but --csv and --no-progress (the command's outputs).
void add_widths_query_options(Command& c, tb::WidthsOptions& o);
void add_widths_output_options(Command& c, tb::WidthsOptions& o);

}  // namespace normgen::cli
