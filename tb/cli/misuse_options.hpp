#pragma once
// `normgen run --misuse KIND [--misuse-after S] [--stop-cycles K]`: the driver commits one
// protocol misuse on the first line on purpose, so the checkers' reports and the device's
// response can be seen in the report and the VCD (docs/misuse.md).
#include <string>
#include <vector>

#include "line_job.hpp"
#include "command_line.hpp"

namespace normgen::cli {

void add_misuse_options(CommandLine& c);  // --misuse, --misuse-after, --stop-cycles, --reset-after

// The jobs of a run of `lines` clean lines with the misuse of `o` (if any) committed first; the
// index of the misused line in them (or -1). `--reset-after S` is `--misuse reset-mid-line
// --misuse-after S`.
struct MisusePlan {
    std::vector<tb::LineJob> jobs;
    int misused_line = -1;
};
MisusePlan plan_misuse(const CommandLine& o, const tb::LineJob& clean, long long lines, const DeviceConfig& config);
bool has_misuse(const CommandLine& o);  // --misuse or --reset-after given

}  // namespace normgen::cli
