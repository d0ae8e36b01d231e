#pragma once
// CLI11 with typed options (widths, render, verilog): CLI11 parses, checks the ranges and prints
// the help; the model checks the rest (InputError). The older commands keep their contract
// messages through CommandLine (command_line.hpp); both report the same way.
#include <optional>
#include <ostream>
#include <string>

#include <CLI/CLI.hpp>

#include "commands.hpp"

namespace normgen::cli {

// Parses `args` into `app`. Returns an exit code when the command is over: 0 after --help (on
// standard output, checked: InputError if it cannot be written), 2 after a parse error (one line on standard error). Returns nullopt
// when the command should go on.
std::optional<int> parse_thin(CLI::App& app, const Args& args);

// "normgen sweep --widths 8..10": the command as given, for a CSV header.
std::string command_text(const std::string& program, const Args& args);

// Where a command prints its report: standard output, or with --quiet nowhere (and no "wrote"
// lines on standard error); errors and exit codes are the same either way.
std::ostream& report_out(bool quiet);

// Standard output flushed and checked after `what` was written to it (InputError if it failed).
void check_stdout(const char* what);

}  // namespace normgen::cli
