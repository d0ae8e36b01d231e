#pragma once
// The options every command shares (app/common/device_request reads them): device configuration (widths, rounding, variant and its
// per-open-point switches) and the line (N_A, N_B, pixel count).
#include "app/common/command_line.hpp"

namespace normgen::cli {

void add_device_options(CommandLine& c);  // --variant, --width, ...
void add_line_options(CommandLine& c);  // --na, --nb, --pixels
void add_setup_options(CommandLine& c);  // --setup, --setup-guard-bits (run, ref, sweep)
void add_report_options(CommandLine& c);  // --rows, --target-shade8, --quiet (run, ref)

}  // namespace normgen::cli
