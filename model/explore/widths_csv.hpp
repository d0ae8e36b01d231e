#pragma once
// The CSV of `normgen widths` (columns documented in docs/exploration.md, "Certified widths"):
// one row per (form, pixels, kind). A contract: extend by appending columns.
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <normgen/explore/sweep_csv.hpp>
#include <normgen/explore/width_chooser.hpp>

namespace normgen::explore {

extern const std::vector<std::string> widths_columns;

struct WidthsRow {
    std::string form;
    long long pixels = 0;
    WidthTarget target;
    const Form* form_model = nullptr;  // for the axes it uses
    WidthAnswer answer;
    BoundDomain domain;                         // the lines the answer covers
    std::optional<double> patent_total_cost_ge;  // the patent's certified answer for the same n and target
};

void write_widths_header(std::ostream& out, const HeaderKeys& keys);
void write_widths_row(std::ostream& out, const WidthsRow& row);

}  // namespace normgen::explore
