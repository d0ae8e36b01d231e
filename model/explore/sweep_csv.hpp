#pragma once
// The sweep's CSV files (columns documented in docs/exploration.md, "CSV columns": a contract,
// extend only by appending columns and raising csv_version).
#include <ostream>
#include <string>
#include <vector>

#include <normgen/explore/csv_cells.hpp>
#include <normgen/explore/sweep.hpp>

namespace normgen::explore {

constexpr int csv_version = 3;  // 2: cost_ge, na, nb appended; 3: depth_levels, clock_mhz, normals_per_s
extern const std::vector<std::string> summary_columns;    // one row per grid point
extern const std::vector<std::string> per_pixel_columns;  // one row per pixel of every grid point

// results[k] is the row of grid index first_index + k (CSV order): all rows, or one shard's.
void write_summary_csv(std::ostream& out, const std::vector<LinePoint>& lines, const std::vector<FormPoint>& points,
                       const std::vector<SweepResult>& results, const HeaderKeys& keys, long long first_index = 0);
void write_per_pixel_csv(std::ostream& out, const std::vector<LinePoint>& lines, const std::vector<FormPoint>& points,
                         const std::vector<SweepResult>& results, const HeaderKeys& keys, long long first_index = 0);

}  // namespace normgen::explore
