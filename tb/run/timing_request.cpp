#include "run/timing_request.hpp"

#include <cmath>

#include <normgen/ref/input_error.hpp>
#include "run/run_timing.hpp"

namespace normgen::tb {

using sc_core::sc_time;

double parse_clock_ns(const OptionValues& o) {
    const double ns = o.real("--clock-ns", 100.0, 0.0, 1e9);
    const double half_ps = ns * 1000 / 2;
    if (half_ps < 1 || std::fabs(half_ps - std::round(half_ps)) > 1e-6)
        throw InputError("--clock-ns must be a multiple of 0.002 (2 ps: each half period of clock 32 a whole 1 ps), "
                         "in [0.002, 1e+09], got '" + o.text("--clock-ns", "") + "'");
    return ns;
}

sc_time parse_quantum(const OptionValues& o) {
    const sc_time quantum(o.real("--quantum-ns", 1000, 0.0, 1e9), sc_core::SC_NS);
    if (quantum == sc_core::SC_ZERO_TIME)
        throw InputError("--quantum-ns must be at least 0.001 (the 1 ps time resolution), got '" +
                         o.text("--quantum-ns", "") + "'");
    return quantum;
}

double run_clock_ns(const OptionValues& o, int width) {
    if (o.has("--clock-ns")) return parse_clock_ns(o);
    const pin::DelayProfile delays = tb::delays_from_text(o.text("--delays", "zero"), o.value("--delay"), width);
    if (delays.is_zero()) return parse_clock_ns(o);
    return tb::minimum_clock_ns(delays, tb::limits_from_text(delays, o.value("--timing-limits")));
}

void apply_delay_options(const OptionValues& o, int width, tb::RunRequest& run) {
    run.delays = tb::delays_from_text(o.text("--delays", "zero"), o.value("--delay"), width);
    run.timing_limits = tb::limits_from_text(run.delays, o.value("--timing-limits"));
}

}  // namespace normgen::tb
