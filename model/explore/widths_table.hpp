#pragma once
// The table `normgen widths` prints for a person: the domain in one line, then per form, n and
// target the certified and the unbroken answer with bound, worst line found, total cost and its
// share of the patent's. The CSV (widths_csv.hpp) carries the same rows in full.
#include <ostream>
#include <vector>

#include <normgen/explore/widths_csv.hpp>

namespace normgen::explore {

struct WidthsTable {
    BoundDomain domain;  // min_pixels, psi and set-up error (pixels: per row)
    std::vector<WidthsRow> rows;
    Objective objective = Objective::area;  // other than area: the depth, clock and rate columns too
};

void write_widths_table(std::ostream& out, const WidthsTable& table);

}  // namespace normgen::explore
