#pragma once
// The short human-readable report of one line: set-up, normals against the ideal slerp, summary.
#include <ostream>
#include <string>

#include <normgen/ref/line_record.hpp>

namespace normgen::report {

void print_setup(std::ostream& out, const ref::LineRecord& record);
// One line per pixel, up to `max_rows` (the first and last halves when longer).
void print_normals(std::ostream& out, const ref::LineRecord& record, std::size_t max_rows);
void print_accuracy(std::ostream& out, const ref::LineRecord& record);
// One row per line: its ends, psi and accuracy (runs of several lines, --lines FILE).
void print_line_table(std::ostream& out, const std::vector<ref::LineRecord>& records);
// The last line of `run` and `ref`: the worst in-line normal of every line in 8-bit shade LSB (and
// degrees) against `target_shade8`, "above" or "within" it; the exit code does not depend on it.
// `target_option` and `widths_command`, if not empty, are the command line's names for the target
// and for the command that chooses widths ("--target-shade8", "normgen widths --pixels").
void print_verdict(std::ostream& out, const std::vector<ref::LineRecord>& records, double target_shade8,
                   const std::string& target_option = "", const std::string& widths_command = "");

}  // namespace normgen::report
