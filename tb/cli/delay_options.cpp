#include "delay_options.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <functional>

#include "input_error.hpp"
#include "timing_paths.hpp"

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

sc_time parse_time(const std::string& text, const std::string& option) {
    const std::string allowed = option + " takes times like 10ns, 2.5ns, 800ps, 1us (>= 0), got '" + text + "'";
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(text.c_str(), &end);
    if (text.empty() || end == text.c_str() || errno == ERANGE || !std::isfinite(value) || value < 0)
        throw InputError(allowed);
    std::string unit(end);
    unit.erase(0, unit.find_first_not_of(' '));
    double scale_ns = 1;
    if (unit == "ps")
        scale_ns = 1e-3;
    else if (unit == "us")
        scale_ns = 1e3;
    else if (!unit.empty() && unit != "ns")
        throw InputError(allowed);
    if (value * scale_ns > 1e9) throw InputError(option + " times must be at most 1 s, got '" + text + "'");
    const sc_time t(value * scale_ns, sc_core::SC_NS);
    if (value > 0 && t == sc_core::SC_ZERO_TIME)
        throw InputError(option + " '" + text + "' is below the time resolution (1 ps)");
    return t;
}

namespace {
// "key=value,key=value": calls `apply` for each pair; InputError on a malformed list or a key
// given twice (which of the two was meant is a guess).
void for_each_pair(const std::string& list, const std::string& option,
                   const std::function<void(const std::string&, const std::string&)>& apply) {
    std::set<std::string> seen;
    std::size_t start = 0;
    while (start <= list.size()) {
        const std::size_t comma = std::min(list.find(',', start), list.size());
        const std::string item = list.substr(start, comma - start);
        const std::size_t eq = item.find('=');
        if (eq == std::string::npos || eq == 0)
            throw InputError(option + " takes KEY=TIME[,KEY=TIME...], got '" + list + "'");
        if (!seen.insert(item.substr(0, eq)).second)
            throw InputError(option + ": '" + item.substr(0, eq) + "' given twice in '" + list + "'");
        apply(item.substr(0, eq), item.substr(eq + 1));
        start = comma + 1;
    }
}
}  // namespace

pin::DelayProfile parse_delay_profile(const CommandLine& o, int width) {
    const std::string profile = o.text("--delays", "zero");
    pin::DelayProfile delays;
    if (profile == "typical")
        delays = pin::DelayProfile::typical(width);
    else if (profile != "zero")
        throw InputError("--delays must be zero or typical, got '" + profile + "'");
    if (const auto list = o.value("--delay")) {
        for_each_pair(*list, "--delay", [&delays](const std::string& type, const std::string& time) {
            sc_time* field = delays.of(type);
            if (!field) {
                std::string types;
                for (const char* t : pin::DelayProfile::block_types) types += std::string(types.empty() ? "" : ", ") + t;
                throw InputError("--delay: unknown block type '" + type + "' (one of " + types + ")");
            }
            *field = parse_time(time, "--delay " + type);
        });
    }
    return delays;
}

tb::TimingLimits parse_timing_limits(const CommandLine& o, const pin::DelayProfile& delays) {
    tb::TimingLimits limits = delays.is_zero() ? tb::TimingLimits::for_zero_delay() : tb::TimingLimits::for_ttl();
    if (const auto list = o.value("--timing-limits")) {
        for_each_pair(*list, "--timing-limits", [&limits](const std::string& key, const std::string& time) {
            sc_time* field = nullptr;
            if (key == "setup") field = &limits.setup;
            if (key == "hold") field = &limits.hold;
            if (key == "pulse") field = &limits.min_pulse;
            if (!field) throw InputError("--timing-limits: unknown key '" + key + "' (one of setup, hold, pulse)");
            *field = parse_time(time, "--timing-limits " + key);
        });
    }
    return limits;
}

double run_clock_ns(const CommandLine& o, int width) {
    if (o.has("--clock-ns")) return parse_clock_ns(o);
    const pin::DelayProfile delays = parse_delay_profile(o, width);
    if (delays.is_zero()) return parse_clock_ns(o);
    const tb::TimingLimits limits = parse_timing_limits(o, delays);
    double period = 0;
    for (const tb::TimingPath& p : tb::clocked_paths(delays, sc_core::sc_time(100, sc_core::SC_NS), limits.setup))
        period = std::max(period, p.min_period_ns);
    return std::ceil(period);
}

void apply_delay_options(const CommandLine& o, int width, tb::RunRequest& run) {
    run.delays = parse_delay_profile(o, width);
    run.timing_limits = parse_timing_limits(o, run.delays);
}

}  // namespace normgen::cli
