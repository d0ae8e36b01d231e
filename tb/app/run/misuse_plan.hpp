#pragma once
// A run's lines with one protocol misuse committed first on purpose (docs/misuse.md): the
// driver's jobs for `repeat` clean lines and the misuse asked for, checked against the line
// (strobes), the counter (start-without-load) and the record limit. FieldErrors name misuse,
// misuse_after, stop_cycles, reset_after (reset_after S is misuse reset-mid-line after S).
#include <optional>
#include <string>
#include <vector>

#include <normgen/ref/device_config.hpp>
#include "sim/line_job.hpp"

namespace normgen::tb {

// The defaults of --misuse-after (below the line's strobes, else 0) and --stop-cycles, and its range.
constexpr long long default_misuse_after = 5, default_stop_cycles = 4, min_stop_cycles = 2, max_stop_cycles = 1000000;

struct MisuseRequest {
    std::optional<std::string> misuse;                             // the kind, as given
    std::optional<long long> misuse_after, stop_cycles, reset_after;  // as given (each in its option's range)
};

struct MisusePlan {
    std::vector<LineJob> jobs;
    int misused_line = -1;  // index in jobs, or -1
};

// `max_recorded_normals`: the run's record limit, a line counting 16 normals more.
MisusePlan plan_misuse(const MisuseRequest& ask, const LineJob& clean, long long repeat, const DeviceConfig& config,
                       long long max_recorded_normals);

}  // namespace normgen::tb
