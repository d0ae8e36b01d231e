#pragma once
// One function per `normgen` sub-command; each returns the process exit code
// (0 all checks hold, 1 a check failed, 2 bad input).
#include <string>
#include <vector>

namespace normgen::cli {

using Args = std::vector<std::string>;

int command_ref(const Args& args);
int command_sweep(const Args& args);
int command_run(const Args& args);
int command_netlist(const Args& args);
int command_compare(const Args& args);
int command_widths(const Args& args);
int command_render(const Args& args);
int command_verilog(const Args& args);

}  // namespace normgen::cli
