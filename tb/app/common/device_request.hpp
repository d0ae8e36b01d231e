#pragma once
// The device and the line every command reads from its options (app/common/device_options
// declares them): --variant, --width, ... into a DeviceConfig; --na, --nb, --pixels, --lines into
// line setups.
#include <optional>
#include <string>
#include <vector>

#include "app/common/device_options.hpp"
#include <normgen/ref/device_config.hpp>
#include <normgen/ref/line_setup.hpp>
#include <normgen/ref/vec3.hpp>

namespace normgen::tb {

DeviceConfig device_config(const DeviceOptions& options);

struct LineRequest {
    ref::Vec3 na, nb;
    long long pixels;
};
// --pixels in [3, the largest count counter 14 holds, at most max_recorded_normals].
LineRequest line_request(const LineOptions& options, const DeviceConfig& config);

// The lines of `run` and `ref`: --lines FILE (one row `ax,ay,az bx,by,bz` each, --pixels
// pixels, excluding --na/--nb), else the line of --na/--nb. A --lines value of digits only is not
// a file: both commands refuse it (write ./K for a file named K; run's repeat count is --repeat).
bool lines_from_file(const std::optional<std::string>& lines);
// --setup exact|device and --setup-guard-bits: ref::setup_exact, ref::setup_auto_guard_bits or G.
int setup_guard_bits(const SetupOptions& options);
// `line`: line_request's, read once.
std::vector<ref::LineSetup> line_setups(const LineOptions& options, const SetupOptions& setup,
                                        const std::optional<std::string>& lines, const DeviceConfig& config,
                                        const LineRequest& line);

}  // namespace normgen::tb
