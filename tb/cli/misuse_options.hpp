#pragma once
// `normgen run --misuse KIND [--misuse-after S] [--stop-cycles K]`, `--reset-after S`: the
// driver commits one protocol misuse on the first line on purpose (tb::plan_misuse,
// docs/misuse.md).
#include "command_line.hpp"
#include "misuse_plan.hpp"

namespace normgen::cli {

void add_misuse_options(CommandLine& c);  // --misuse, --misuse-after, --stop-cycles, --reset-after

tb::MisusePlan plan_misuse(const CommandLine& o, const tb::LineJob& clean, long long lines, const DeviceConfig& config);

}  // namespace normgen::cli
