#pragma once
// `normgen compare`'s options, each declared once in options.cpp and bound to a slot of
// CompareOptions (app/compare/session reads them).
#include <optional>
#include <string>

#include "app/common/command_line.hpp"
#include "app/common/device_options.hpp"

namespace normgen::tb {

// Both models' outcomes are kept, so the normals of a compare are bounded (docs/performance.md).
constexpr long long max_compared_normals = 1LL << 24;

struct CompareOptions {
    DeviceOptions device;
    std::optional<long long> lines, seed, min_pixels, max_pixels, show;
    std::optional<double> clock_ns, quantum_ns, reset_fraction;
    bool quiet = false;
    std::optional<std::string> coverage;
};

}  // namespace normgen::tb

namespace normgen::cli {

extern const IntegerOption compare_lines_option, compare_seed_option, min_pixels_option, max_pixels_option, show_option;
extern const NumberOption compare_reset_fraction_option;

void add_compare_options(Command& c, tb::CompareOptions& o);

}  // namespace normgen::cli
