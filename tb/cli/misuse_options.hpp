#pragma once
// `normgen run --misuse KIND [--misuse-after S] [--stop-cycles K]`, `--reset-after S`: the
// driver commits one protocol misuse on the first line on purpose (tb::plan_misuse,
// docs/misuse.md).
#include "command_line.hpp"

namespace normgen::cli {

void add_misuse_options(CommandLine& c);  // --misuse, --misuse-after, --stop-cycles, --reset-after

}  // namespace normgen::cli
