#include "delay_options.hpp"

namespace normgen::cli {

void add_delay_options(CommandLine& c) {
    const char* const group = "Delays and timing checks";
    c.value("--delays", "zero|typical",
            "block propagation delays: zero (cycle view, default) or the typical 74LS figures of docs/timing.md "
            "(gate 10, flip-flop 25, counter 16, register 21, mux 15, multiplier 100, adder 58 ns at W=16)", group);
    c.value("--delay", "TYPE=TIME[,...]",
            "override one block type: gate, flip-flop, counter, register, mux, multiplier, adder; TIME like 10ns, "
            "2.5ns, 800ps (bare number: ns)", group);
    c.value("--timing-limits", "K=TIME[,...]",
            "timing checks: setup, hold (window around every write / count / strobe edge), pulse (narrower pulses "
            "on 34-37 are glitches); default 0 with zero delays (same-instant races only), else 20/5/20 ns", group);
}

}  // namespace normgen::cli
