#include "misuse_options.hpp"

namespace normgen::cli {

void add_misuse_options(CommandLine& c) {
    const char* const group = "Protocol misuse";
    c.value("--misuse", "KIND",
            "the driver commits one protocol misuse on the first line, then runs the --lines clean lines "
            "(docs/misuse.md): reset-mid-line, start-while-busy, load-while-busy, start-without-load (a second "
            "Start with no load; 2^K strobes from the wrapped counter 14), clock-stopped, load-held-low, "
            "overlapping-writes", group);
    c.value("--misuse-after", "S", "commit it after S strobes of the line (default 5; below the strobes)", group);
    c.value("--stop-cycles", "K", "clock-stopped: periods clock 32 stays stopped (default 4)", group);
    c.value("--reset-after", "S", "the same as --misuse reset-mid-line --misuse-after S", group);
}

}  // namespace normgen::cli
