// `normgen render`: shaded surfaces through the device (issue 13, docs/render.md). A scanline
// renderer draws a procedural surface with Phong shading; every span's normals come from the
// chosen form and widths, and every pixel is compared with exact slerp and the analytic normal.
#include <iostream>

#include "form_registry.hpp"
#include "input_error.hpp"
#include "render_session.hpp"
#include "scene.hpp"
#include "supported_config.hpp"
#include "thin_cli.hpp"

namespace normgen::cli {

namespace {
constexpr int min_size = 8, max_size = 2048;  // 2048^2 samples are about 0.4 GB
constexpr int max_simulated_size = 512;        // --model pin|tlm: 512^2 through the pins in under 1 s

struct RenderRequest {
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

void add_options(CLI::App& app, RenderRequest& r) {
    app.add_option("--surface", r.surface, render::surface_names_help)->required();
    app.add_option("--size", r.size, "image width and height, pixels")->required()->check(CLI::Range(min_size, max_size));
    app.add_option("--form", r.form, std::string("form computing the spans: ") + explore::form_names_help)
        ->capture_default_str();
    app.add_option("--width", r.arith.width, "W, normal registers, bits, 6..48")->capture_default_str();
    app.add_option("--cos-width", r.arith.cos_width, "C, register 13 (or the form's C axis), bits, 6..48")
        ->capture_default_str();
    app.add_option("--rounding", r.rounding, "product cuts: truncate or nearest")->capture_default_str();
    app.add_option("--carry-in", r.arith.carry_in, "adders 1/5/9: 0 (patent literal) or 1 (corrected)")
        ->capture_default_str();
    app.add_option("--model", r.model,
                   "ref (reference arithmetic), tlm (the TLM model) or pin (the pin-level model behind the TLM-to-pin "
                   "transactor): one span a line, patent form, --size up to " + std::to_string(max_simulated_size))
        ->capture_default_str();
    app.add_option("--specular-exp", r.specular_exp, "Phong specular exponent")
        ->capture_default_str()
        ->check(CLI::Range(1.0, 1000.0));
    app.add_option("--csv", r.csv, "per-pixel CSV (docs/render.md)")->required();
    app.add_flag("--quiet", r.quiet, "no summary on standard output, no 'wrote FILE' line; errors and the exit code stay");
}

// make_form names the sweep's --forms; here the option is --form.
std::unique_ptr<explore::Form> make_one_form(const std::string& spec) {
    try {
        return explore::make_form(spec);
    } catch (const InputError& e) {
        std::string message = e.what();
        const std::string sweep_option = "--forms";
        if (message.rfind(sweep_option, 0) == 0) message.erase(0, sweep_option.size());
        throw InputError("--form" + message);
    }
}

std::string command_line(const Args& args) {
    std::string line = "normgen render";
    for (const auto& a : args) line += " " + a;
    return line;
}

// The device the SystemC models stand for: the corrected preset at the requested arithmetic.
DeviceConfig simulated_config(const RenderRequest& r, const render::SpanDevice& device) {
    DeviceConfig config = DeviceConfig::preset("corrected");
    config.arith = r.arith;
    if (r.model == "ref") return config;
    if (r.model != "pin" && r.model != "tlm") throw InputError("--model must be ref, pin or tlm, got '" + r.model + "'");
    if (device.form().name() != "patent")
        throw InputError("--model " + r.model + " simulates the patent's device: it needs --form patent, got '" +
                         device.form().name() + "'");
    if (r.size > max_simulated_size)
        throw InputError("--size must be at most " + std::to_string(max_simulated_size) + " with --model " + r.model +
                         " (one simulated line per span), got " + std::to_string(r.size));
    if (const std::string why = tlm_model::unsupported_reason(config); !why.empty())
        throw InputError("--model " + r.model + ": the SystemC models do not run this configuration (" + why + ")");
    return config;
}
}  // namespace

int command_render(const Args& args) {
    CLI::App app{"Draws a procedural surface with Phong shading; every span's normals go through the device's\n"
                 "set-up and recurrence at the chosen form and widths (docs/render.md).",
                 "render"};
    RenderRequest r;
    add_options(app, r);
    if (const auto done = parse_thin(app, args)) return *done;

    r.arith.rounding = ref::parse_rounding(r.rounding);
    const render::SpanDevice device(make_one_form(r.form), r.arith);
    tb::RenderJob job{command_line(args), r.surface, r.size, tb::RenderModel::ref, simulated_config(r, device),
                      r.rounding, r.specular_exp, r.csv, "--csv"};
    if (r.model != "ref") job.model = r.model == "pin" ? tb::RenderModel::pin : tb::RenderModel::tlm;
    tb::render_session(job, device, report_out(r.quiet));
    check_stdout("the summary");
    return 0;
}

}  // namespace normgen::cli
