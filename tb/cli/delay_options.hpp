#pragma once
// `normgen run` options for propagation delays and timing checks (docs/timing.md):
//   --delays zero|typical          the profile (zero: cycle view; typical: 74LS parts)
//   --delay TYPE=TIME[,...]        per-block-type overrides, e.g. gate=10ns,multiplier=60ns
//   --timing-limits KEY=TIME[,...] set-up / hold windows and the glitch threshold
#include "command_line.hpp"

namespace normgen::cli {

void add_delay_options(CommandLine& c);

}  // namespace normgen::cli
