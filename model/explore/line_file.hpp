#pragma once
// Batch line input (`--lines FILE` of sweep and ref): one line per row, `ax,ay,az bx,by,bz`;
// `#` starts a comment, blank rows are skipped. Every error names the file and the row.
#include <string>
#include <utility>
#include <vector>

#include <normgen/ref/vec3.hpp>

namespace normgen::explore {

constexpr long long max_file_lines = 1000000;
// Every row is read with a cap, so an endless or binary file is an error, not all of memory.
constexpr long long max_file_rows = 4 * max_file_lines;  // lines, comments and blank rows
constexpr long long max_row_chars = 4096;

using LineEnds = std::pair<ref::Vec3, ref::Vec3>;

// InputError naming `option`, the file and the row for an unreadable file, a malformed row, a
// zero or non-finite vector, a row longer than max_row_chars, more than max_file_rows rows, ends more than max_psi_deg apart, or no line at all.
std::vector<LineEnds> read_line_file(const std::string& path, const std::string& option);

}  // namespace normgen::explore
