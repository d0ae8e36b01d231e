// `normgen render`: shaded surfaces through the device (docs/render.md). A scanline
// renderer draws a procedural surface with Phong shading; every span's normals come from the
// chosen form and widths, and every pixel is compared with exact slerp and the analytic normal.
#include "app/common/command_line.hpp"
#include <normgen/explore/form_registry.hpp>
#include "app/render/request.hpp"
#include <normgen/render/scene.hpp>
#include "output/standard_output.hpp"

namespace normgen::cli {

namespace {
void add_options(CLI::App& app, tb::RenderOptions& r) {
    const std::string widths_range = std::to_string(ref::min_width) + ".." + std::to_string(ref::max_width);
    app.add_option("--surface", r.surface, render::surface_names_help)->required()->option_text("SURFACE");
    app.add_option("--size", r.size,
                   "image width and height, pixels, " + std::to_string(tb::min_render_size) + ".." +
                       std::to_string(tb::max_render_size))
        ->required()
        ->option_text("PX")
        ->check(integer_in("--size", tb::min_render_size, tb::max_render_size));
    app.add_option("--form", r.form, std::string("form computing the spans: ") + explore::form_names_help)
        ->option_text("FORM")
        ->capture_default_str();
    app.add_option("--width", r.arith.width, "W, normal registers, bits, " + widths_range)
        ->option_text("W")
        ->capture_default_str();
    app.add_option("--cos-width", r.arith.cos_width, "C, register 13 (or the form's C axis), bits, " + widths_range)
        ->option_text("C")
        ->capture_default_str();
    app.add_option("--rounding", r.rounding, "product cuts: truncate or nearest")
        ->option_text("truncate|nearest")
        ->capture_default_str();
    app.add_option("--carry-in", r.arith.carry_in, "adders 1/5/9: 0 (patent literal) or 1 (corrected)")
        ->option_text("0|1")
        ->capture_default_str();
    app.add_option("--model", r.model,
                   "ref (reference arithmetic), tlm (the TLM model) or pin (the pin-level model behind the TLM-to-pin "
                   "transactor): one span a line, patent form, --size up to " +
                       std::to_string(tb::max_simulated_size))
        ->option_text("ref|tlm|pin")
        ->capture_default_str();
    app.add_option("--specular-exp", r.specular_exp, "Phong specular exponent, 1..1000")
        ->option_text("E")
        ->capture_default_str()
        ->check(number_in("--specular-exp", 1.0, 1000.0));
    app.add_option("--csv", r.csv, "per-pixel CSV (docs/render.md)")->required()->option_text("FILE");
    app.add_flag("--quiet", r.quiet,
                 "no summary on standard output, no 'wrote FILE' line; errors and the exit code stay");
}
}  // namespace

int command_render(const Args& args) {
    CLI::App app{
        "Draws a procedural surface with Phong shading; every span's normals go through the device's\n"
        "set-up and recurrence at the chosen form and widths (docs/render.md).",
        "normgen render"};
    curate_help(app, "normgen render");
    tb::RenderOptions r;
    add_options(app, r);
    if (const auto done = parse(app, args)) return *done;
    tb::render_session(r, command_text("normgen render", args), output::report_stream(r.quiet));
    output::finish_standard_output("the summary");
    return 0;
}

}  // namespace normgen::cli
