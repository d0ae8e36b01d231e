#pragma once
// The report of `normgen run` on standard output: what the literal switches are known to do, the
// delays, the shown line (set-up, normals, accuracy), a row per line, the model's own checks and
// the verdict ("result: PASS (0 error(s))"), then the accuracy verdict against the shade target.
#include <ostream>
#include <string>

#include <normgen/ref/device_config.hpp>
#include "report/run_outcome.hpp"

namespace normgen::report {

struct RunReportLayout {
    std::size_t rows = 40;    // normals of the shown line printed
    bool line_table = false;  // one row per line
    long long pixels = 0;     // of each line: the strobes the handshake expects
    double target_shade8 = 0.5;  // the verdict's target, 8-bit shade LSB
    // How the command line names the target and asks for widths, for the verdict's hints (none if empty).
    std::string target_option;   // "--target-shade8"
    std::string widths_command;  // "normgen widths --pixels"
};

// Before the run, so that the checkers' findings on standard error come after them: the literal
// switches' notes, and the delays of the pin-level model (null for the TLM model).
void print_run_preamble(std::ostream& out, const DeviceConfig& config, const pin::DelayProfile* delays);
void print_run_report(std::ostream& out, const DeviceConfig& config, const RunOutcome& outcome,
                      const RunReportLayout& layout);

}  // namespace normgen::report
