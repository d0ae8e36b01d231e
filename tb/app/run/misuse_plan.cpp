#include "app/run/misuse_plan.hpp"

#include <map>

#include "app/common/field_text.hpp"
#include <normgen/ref/input_error.hpp>

namespace normgen::tb {

namespace {
const std::map<std::string, Misuse> kinds = {
    {"reset-mid-line", Misuse::reset_mid_line},         {"start-while-busy", Misuse::start_while_busy},
    {"load-while-busy", Misuse::load_while_busy},       {"start-without-load", Misuse::start_without_load},
    {"clock-stopped", Misuse::clock_stopped},           {"load-held-low", Misuse::load_held_low},
    {"overlapping-writes", Misuse::overlapping_writes},
};

Misuse parse_kind(const MisuseRequest& request) {
    if (request.reset_after) {
        if (request.misuse) throw FieldError({"reset_after", "misuse"}, "reset_after and misuse exclude each other");
        return Misuse::reset_mid_line;
    }
    const std::string name = request.misuse.value_or("");
    const auto it = kinds.find(name);
    if (it != kinds.end()) return it->second;
    std::string list;
    for (const auto& [k, v] : kinds) list += (list.empty() ? "" : ", ") + k;
    throw FieldError({"misuse"}, "misuse must be one of " + list + ", got '" + name + "'");
}
}  // namespace

MisusePlan plan_misuse(const MisuseRequest& request, const LineJob& clean, long long repeat, const DeviceConfig& config,
                       long long max_recorded_normals) {
    MisusePlan plan;
    for (const auto& [given, field] :
         {std::pair{&request.misuse_after, "misuse_after"}, std::pair{&request.stop_cycles, "stop_cycles"}})
        if (*given && !request.misuse)
            throw FieldError({field, "misuse"},
                             std::string(field) + " needs misuse (it says when or how long to misuse the protocol)");
    if (!request.misuse && !request.reset_after) {
        plan.jobs.assign(static_cast<std::size_t>(repeat), clean);
        return plan;
    }
    const Misuse kind = parse_kind(request);
    const std::string name = request.misuse.value_or("");
    LineJob misused = clean;
    misused.misuse = kind;
    const long long strobes = clean.expected_strobes;
    if (is_mid_line(kind)) {
        const std::optional<long long>& after = request.reset_after ? request.reset_after : request.misuse_after;
        misused.after_strobes =
            !after ? (default_misuse_after < strobes ? default_misuse_after : 0)
                   : integer_in_range(request.reset_after ? "reset_after" : "misuse_after", *after, 0, strobes - 1,
                                      "the line has " + std::to_string(strobes) + " strobes");
    } else if (request.misuse_after) {
        throw FieldError({"misuse_after"}, "misuse_after applies to the mid-line kinds, not " + name);
    }
    if (kind == Misuse::clock_stopped) misused.stop_cycles = request.stop_cycles.value_or(default_stop_cycles);
    else if (request.stop_cycles)
        throw FieldError({"stop_cycles", "misuse"}, "stop_cycles applies to misuse clock-stopped only");
    if (kind == Misuse::start_without_load) {
        // Counter 14 stopped at 0 wraps to 2^K - 1: the Start without a load gives 2^K strobes.
        constexpr int widest_replay = 22;
        if (config.counter_width > widest_replay)
            throw FieldError({"misuse", "counter_width"},
                             "misuse start-without-load needs counter_width at most " + std::to_string(widest_replay) +
                                 " (it gives 2^K strobes), got " + std::to_string(config.counter_width));
        misused.expected_strobes = 1LL << config.counter_width;
        plan.jobs.push_back(clean);
    }
    plan.misused_line = static_cast<int>(plan.jobs.size());
    plan.jobs.push_back(misused);
    for (long long k = 0; k < repeat; ++k) plan.jobs.push_back(clean);
    // The record limit holds for the misused line too (2^K strobes from a wrapped counter 14).
    long long recorded = 0;
    for (const LineJob& job : plan.jobs) recorded += job.expected_strobes + 16;
    if (recorded > max_recorded_normals)
        throw FieldError({"misuse", "counter_width", "pixels", "repeat"},
                         "misuse " + name + ": the run would record " + std::to_string(recorded) +
                             " normals (the misused line " + std::to_string(misused.expected_strobes) +
                             "), more than the per-run record limit " + std::to_string(max_recorded_normals) +
                             ": lower counter_width, pixels or repeat");
    return plan;
}

}  // namespace normgen::tb
