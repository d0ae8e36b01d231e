#include "app/run/delays.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <set>

#include <normgen/ref/input_error.hpp>
#include "sim/timing_paths.hpp"

namespace normgen::tb {

using sc_core::sc_time;

sc_time parse_time(const std::string& text, const std::string& field, const std::string& what) {
    const std::string name = what.empty() ? field : field + " " + what;
    const auto fail = [&field](const std::string& message) { return FieldError({field}, message); };
    const std::string allowed = name + " takes times like 10ns, 2.5ns, 800ps, 1us (>= 0), got '" + text + "'";
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(text.c_str(), &end);
    if (text.empty() || end == text.c_str() || errno == ERANGE || !std::isfinite(value) || value < 0)
        throw fail(allowed);
    std::string unit(end);
    unit.erase(0, unit.find_first_not_of(' '));
    double scale_ns = 1;
    if (unit == "ps") scale_ns = 1e-3;
    else if (unit == "us") scale_ns = 1e3;
    else if (!unit.empty() && unit != "ns") throw fail(allowed);
    if (value * scale_ns > 1e9) throw fail(name + " times must be at most 1 s, got '" + text + "'");
    const sc_time t(value * scale_ns, sc_core::SC_NS);
    if (value > 0 && t == sc_core::SC_ZERO_TIME)
        throw fail(name + " '" + text + "' is below the time resolution (1 ps)");
    return t;
}

namespace {
// "key=value,key=value": calls `apply` for each pair; FieldError on a malformed list or a key
// given twice (which of the two was meant is a guess).
void for_each_pair(const std::string& list, const std::string& field,
                   const std::function<void(const std::string&, const std::string&)>& apply) {
    std::set<std::string> seen;
    std::size_t start = 0;
    while (start <= list.size()) {
        const std::size_t comma = std::min(list.find(',', start), list.size());
        const std::string item = list.substr(start, comma - start);
        const std::size_t eq = item.find('=');
        if (eq == std::string::npos || eq == 0)
            throw FieldError({field}, field + " takes KEY=TIME[,KEY=TIME...], got '" + list + "'");
        if (!seen.insert(item.substr(0, eq)).second)
            throw FieldError({field}, field + ": '" + item.substr(0, eq) + "' given twice in '" + list + "'");
        apply(item.substr(0, eq), item.substr(eq + 1));
        start = comma + 1;
    }
}
}  // namespace

pin::DelayProfile delays_from_text(const std::string& profile, const std::optional<std::string>& overrides, int width) {
    pin::DelayProfile delays;
    if (profile == "typical") delays = pin::DelayProfile::typical(width);
    else if (profile != "zero") throw FieldError({"delays"}, "delays must be zero or typical, got '" + profile + "'");
    if (!overrides) return delays;
    for_each_pair(*overrides, "delay", [&delays](const std::string& type, const std::string& time) {
        sc_time* field = delays.of(type);
        if (!field) {
            std::string types;
            for (const char* t : pin::DelayProfile::block_types) types += std::string(types.empty() ? "" : ", ") + t;
            throw FieldError({"delay"}, "delay: unknown block type '" + type + "' (one of " + types + ")");
        }
        *field = parse_time(time, "delay", type);
    });
    return delays;
}

TimingLimits limits_from_text(const pin::DelayProfile& delays, const std::optional<std::string>& overrides) {
    TimingLimits limits = delays.is_zero() ? TimingLimits::for_zero_delay() : TimingLimits::for_ttl();
    if (!overrides) return limits;
    for_each_pair(*overrides, "timing_limits", [&limits](const std::string& key, const std::string& time) {
        sc_time* field = nullptr;
        if (key == "setup") field = &limits.setup;
        if (key == "hold") field = &limits.hold;
        if (key == "pulse") field = &limits.min_pulse;
        if (!field)
            throw FieldError({"timing_limits"}, "timing_limits: unknown key '" + key + "' (one of setup, hold, pulse)");
        *field = parse_time(time, "timing_limits", key);
    });
    return limits;
}

double minimum_clock_ns(const pin::DelayProfile& delays, const TimingLimits& limits) {
    double period = 0;
    for (const TimingPath& p : clocked_paths(delays, sc_time(100, sc_core::SC_NS), limits.setup))
        period = std::max(period, p.min_period_ns);
    return std::ceil(period);
}

}  // namespace normgen::tb
