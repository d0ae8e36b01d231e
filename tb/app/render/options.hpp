#pragma once
// `normgen render`'s options, declared once (options.cpp) and bound to RenderOptions, and the
// image they ask for: the surface, the size, the form's device at the given arithmetic, the
// shading. SystemC-free: the Python module's normgen.render reads its keywords through the same code.
#include <memory>
#include <optional>
#include <string>

#include "app/common/command_line.hpp"
#include <normgen/ref/fixed_point.hpp>
#include <normgen/render/scene.hpp>
#include <normgen/render/shading.hpp>
#include <normgen/render/span_device.hpp>

namespace normgen::tb {

constexpr int min_render_size = 8, max_render_size = 2048;  // memory at the limit: docs/performance.md
constexpr int max_simulated_size = 512;  // --model pin|tlm: one simulated line per span (docs/performance.md)

struct RenderOptions {
    std::optional<std::string> surface, form, rounding;
    std::optional<long long> size, width, cos_width, carry_in;
    std::optional<double> specular_exp;
    // The command's model and outputs (not the Python module's).
    std::optional<std::string> model, csv;
    bool quiet = false;
};

struct RenderImageRequest {
    std::string surface;
    int size;
    ref::ArithConfig arith;
    std::unique_ptr<render::SpanDevice> device;
    render::Phong phong;
    render::Scene scene;
};

// The image of the options, checked in this order: size, specular exponent, widths, rounding, form, surface.
RenderImageRequest render_image_request(const RenderOptions& options);
// --model: ref (the reference arithmetic), pin or tlm.
std::string render_model(const RenderOptions& options);

}  // namespace normgen::tb

namespace normgen::cli {

void add_render_image_options(Command& c, tb::RenderOptions& o);  // every option but those below
void add_render_output_options(Command& c, tb::RenderOptions& o);  // --model, --csv, --quiet

}  // namespace normgen::cli
