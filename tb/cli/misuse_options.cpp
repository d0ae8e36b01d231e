#include "misuse_options.hpp"

#include <map>

#include "device_options.hpp"
#include "input_error.hpp"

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

namespace {
const std::map<std::string, tb::Misuse> kinds = {
    {"reset-mid-line", tb::Misuse::reset_mid_line},     {"start-while-busy", tb::Misuse::start_while_busy},
    {"load-while-busy", tb::Misuse::load_while_busy},   {"start-without-load", tb::Misuse::start_without_load},
    {"clock-stopped", tb::Misuse::clock_stopped},       {"load-held-low", tb::Misuse::load_held_low},
    {"overlapping-writes", tb::Misuse::overlapping_writes},
};

tb::Misuse parse_kind(const CommandLine& o) {
    if (o.has("--reset-after")) {
        if (o.has("--misuse")) throw InputError("--reset-after and --misuse exclude each other");
        return tb::Misuse::reset_mid_line;
    }
    const std::string name = o.text("--misuse", "");
    const auto it = kinds.find(name);
    if (it != kinds.end()) return it->second;
    std::string list;
    for (const auto& [k, v] : kinds) list += (list.empty() ? "" : ", ") + k;
    throw InputError("--misuse must be one of " + list + ", got '" + name + "'");
}
}  // namespace

bool has_misuse(const CommandLine& o) { return o.has("--misuse") || o.has("--reset-after"); }

MisusePlan plan_misuse(const CommandLine& o, const tb::LineJob& clean, long long lines, const DeviceConfig& config) {
    MisusePlan plan;
    for (const char* option : {"--misuse-after", "--stop-cycles"})
        if (o.has(option) && !o.has("--misuse"))
            throw InputError(std::string(option) + " needs --misuse (it says when or how long to misuse the protocol)");
    if (!has_misuse(o)) {
        plan.jobs.assign(static_cast<std::size_t>(lines), clean);
        return plan;
    }
    const tb::Misuse kind = parse_kind(o);
    tb::LineJob misused = clean;
    misused.misuse = kind;
    const std::string after_option = o.has("--reset-after") ? "--reset-after" : "--misuse-after";
    const long long strobes = clean.expected_strobes;
    if (tb::is_mid_line(kind))
        misused.after_strobes = o.integer(after_option, 5 < strobes ? 5 : 0, 0, strobes - 1,
                                          "the line has " + std::to_string(strobes) + " strobes");
    else if (o.has("--misuse-after"))
        throw InputError("--misuse-after applies to the mid-line kinds, not " + o.text("--misuse", ""));
    if (kind == tb::Misuse::clock_stopped)
        misused.stop_cycles = o.integer("--stop-cycles", 4, 2, 1000000);
    else if (o.has("--stop-cycles"))
        throw InputError("--stop-cycles applies to --misuse clock-stopped only");
    if (kind == tb::Misuse::start_without_load) {
        // Counter 14 stopped at 0 wraps to 2^K - 1: the Start without a load gives 2^K strobes.
        constexpr int widest_replay = 22;
        if (config.counter_width > widest_replay)
            throw InputError("--misuse start-without-load needs --counter-width at most " +
                             std::to_string(widest_replay) + " (it gives 2^K strobes), got " +
                             std::to_string(config.counter_width));
        misused.expected_strobes = 1LL << config.counter_width;
        plan.jobs.push_back(clean);
    }
    plan.misused_line = static_cast<int>(plan.jobs.size());
    plan.jobs.push_back(misused);
    for (long long k = 0; k < lines; ++k) plan.jobs.push_back(clean);
    // The record limit holds for the misused line too (2^K strobes from a wrapped counter 14).
    long long recorded = 0;
    for (const tb::LineJob& job : plan.jobs) recorded += job.expected_strobes + 16;  // as command_run counts a line
    if (recorded > max_recorded_normals)
        throw InputError("--misuse " + o.text("--misuse", "") + ": the run would record " + std::to_string(recorded) +
                         " normals (the misused line " + std::to_string(misused.expected_strobes) +
                         "), more than the per-run record limit " + std::to_string(max_recorded_normals) +
                         ": lower --counter-width, --pixels or --lines");
    return plan;
}

}  // namespace normgen::cli
