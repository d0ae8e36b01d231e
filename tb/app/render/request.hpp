#pragma once
// `normgen render`'s options as its command.cpp binds them on CLI11, and the render they ask for: the form
// and widths checked, and with --model pin|tlm the limits of the simulated device.
#include <ostream>
#include <string>

#include <normgen/ref/fixed_point.hpp>

namespace normgen::tb {

constexpr int min_render_size = 8, max_render_size = 2048;  // memory at the limit: docs/performance.md
constexpr int max_simulated_size = 512;  // --model pin|tlm: one simulated line per span (docs/performance.md)

struct RenderOptions {
    std::string surface;
    int size = 0;
    std::string form = "patent";
    ref::ArithConfig arith{24, 24, ref::Rounding::nearest, 1};  // the corrected device at its default widths
    std::string rounding = "nearest";
    std::string model = "ref";
    double specular_exp = 20;
    std::string csv;
    bool quiet = false;
};

// The surface rendered through the requested device (tb::render_session); `command_line` heads the CSV.
void render_session(const RenderOptions& options, const std::string& command_line, std::ostream& out);

}  // namespace normgen::tb
