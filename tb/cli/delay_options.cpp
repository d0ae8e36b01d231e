#include "delay_options.hpp"

#include <cmath>

#include "input_error.hpp"
#include "run_timing.hpp"

namespace normgen::cli {

using sc_core::sc_time;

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

double parse_clock_ns(const CommandLine& o) {
    const double ns = o.real("--clock-ns", 100.0, 0.0, 1e9);
    const double half_ps = ns * 1000 / 2;
    if (half_ps < 1 || std::fabs(half_ps - std::round(half_ps)) > 1e-6)
        throw InputError("--clock-ns must be a multiple of 0.002 (2 ps: each half period of clock 32 a whole 1 ps), "
                         "in [0.002, 1e+09], got '" + o.text("--clock-ns", "") + "'");
    return ns;
}

sc_time parse_quantum(const CommandLine& o) {
    const sc_time quantum(o.real("--quantum-ns", 1000, 0.0, 1e9), sc_core::SC_NS);
    if (quantum == sc_core::SC_ZERO_TIME)
        throw InputError("--quantum-ns must be at least 0.001 (the 1 ps time resolution), got '" +
                         o.text("--quantum-ns", "") + "'");
    return quantum;
}

double run_clock_ns(const CommandLine& o, int width) {
    if (o.has("--clock-ns")) return parse_clock_ns(o);
    const pin::DelayProfile delays = tb::delays_from_text(o.text("--delays", "zero"), o.value("--delay"), width);
    if (delays.is_zero()) return parse_clock_ns(o);
    return tb::minimum_clock_ns(delays, tb::limits_from_text(delays, o.value("--timing-limits")));
}

void apply_delay_options(const CommandLine& o, int width, tb::RunRequest& run) {
    run.delays = tb::delays_from_text(o.text("--delays", "zero"), o.value("--delay"), width);
    run.timing_limits = tb::limits_from_text(run.delays, o.value("--timing-limits"));
}

}  // namespace normgen::cli
