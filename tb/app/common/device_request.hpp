#pragma once
// The device and the line every command reads from its options (its command.cpp declares them):
// --variant, --width, ... into a DeviceConfig; --na, --nb, --pixels, --lines into line setups.
#include <vector>

#include <normgen/ref/device_config.hpp>
#include <normgen/ref/line_setup.hpp>
#include "app/common/option.hpp"
#include "app/common/option_values.hpp"
#include <normgen/ref/vec3.hpp>

namespace normgen::tb {

// The device's integer options, declared once (add_device_options shows them, parse_device_config
// reads them): ranges from ref/fixed_point.hpp, defaults a default DeviceConfig's (every preset's).
extern const IntegerOption width_option, cos_width_option, counter_width_option;

DeviceConfig parse_device_config(const OptionValues& options);

// `run` and `ref` keep every normal of a run in memory, so a run has at most this many (its cost
// at the limit: docs/performance.md, "The command line's limits").
constexpr long long max_recorded_normals = 1LL << 22;

struct LineRequest {
    ref::Vec3 na, nb;
    long long pixels;
};
// --pixels in [3, the largest count counter 14 holds, at most max_recorded_normals].
LineRequest parse_line(const OptionValues& options, const DeviceConfig& config);

// The lines of `run` and `ref`: --lines FILE (one row `ax,ay,az bx,by,bz` each, --pixels
// pixels, excluding --na/--nb), else the line of --na/--nb. A --lines value of digits only is not
// a file: both commands refuse it (write ./K for a file named K; run's repeat count is --repeat).
bool lines_from_file(const OptionValues& options);
// --setup exact|device and --setup-guard-bits: ref::setup_exact, ref::setup_auto_guard_bits or G.
int parse_setup_guard_bits(const OptionValues& options);
// `line`: parse_line's, read once.
std::vector<ref::LineSetup> parse_line_setups(const OptionValues& options, const DeviceConfig& config,
                                              const LineRequest& line);

}  // namespace normgen::tb
