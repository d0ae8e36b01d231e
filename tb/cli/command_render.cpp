// `normgen render`: shaded surfaces through the device (issue 13, docs/render.md). A scanline
// renderer draws a procedural surface with Phong shading; every span's normals come from the
// chosen form and widths, and every pixel is compared with exact slerp and the analytic normal.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "form_registry.hpp"
#include "input_error.hpp"
#include "output_set.hpp"
#include "rasteriser.hpp"
#include "render_csv.hpp"
#include "render_summary.hpp"
#include "simulated_spans.hpp"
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

std::string real(double value) {
    std::ostringstream text;
    text << value;
    return text.str();
}

std::string vec(ref::Vec3 v) { return real(v.x) + ";" + real(v.y) + ";" + real(v.z); }

std::string command_line(const Args& args) {
    std::string line = "normgen render";
    for (const auto& a : args) line += " " + a;
    return line;
}

render::HeaderKeys header(const Args& args, const RenderRequest& r, const render::SpanDevice& device,
                          const render::Phong& phong, const render::RenderImage& image,
                          const render::RenderSummary& summary) {
    const explore::Form& form = device.form();
    const auto if_used = [](bool used, const std::string& value) { return used ? value : std::string(); };
    return {{"command", command_line(args)},
            {"surface", r.surface},
            {"size", std::to_string(r.size)},
            {"model", r.model},
            {"form", form.name()},
            {"width", std::to_string(r.arith.width)},
            {"cos_width", if_used(form.uses_cos_width(), std::to_string(r.arith.cos_width))},
            {"rounding", if_used(form.uses_rounding(), r.rounding)},
            {"carry_in", if_used(form.uses_carry_in(), std::to_string(r.arith.carry_in))},
            {"specular_exp", real(phong.exponent)},
            {"ambient", real(phong.ambient)},
            {"diffuse", real(phong.diffuse)},
            {"specular", real(phong.specular)},
            {"light", vec(phong.light)},
            {"viewer", vec(phong.viewer)},
            {"truth", summary.has_truth ? "analytic normal" : "none (a mesh)"},
            {"covered_pixels", std::to_string(summary.covered_pixels)},
            {"triangles", std::to_string(image.stats.triangles)},
            {"spans", std::to_string(image.stats.spans)},
            {"short_spans", std::to_string(image.stats.short_spans)},
            {"antiparallel_triangles", std::to_string(image.stats.antiparallel_triangles)},
            {"antiparallel_spans", std::to_string(image.stats.antiparallel_spans)},
            {"max_err_shade8_lsb", real(summary.device_vs_exact.max)},
            {"shade8_lsb", "shades are 255*I of the Phong intensity I, as reals"}};
}

// printf-style formatting onto std::cout, so check_stdout sees every failure.
template <typename... Values>
void print(const char* format, Values... values) {
    char text[256];
    std::snprintf(text, sizeof text, format, values...);
    std::cout << text;
}

void print_errors(const char* name, const render::MethodErrors& e) {
    print("  %-28s max %9.4f  mean %9.4f shade LSB\n", name, e.max, e.mean);
}

void print_summary(const RenderRequest& r, const render::RenderImage& image, const render::RenderSummary& s,
                   double seconds) {
    print("%s %dx%d: %lld pixels, %lld spans (%lld shorter than 3, %lld antiparallel), longest %lld, %.3f s\n",
          r.surface.c_str(), r.size, r.size, s.covered_pixels, image.stats.spans, image.stats.short_spans,
          image.stats.antiparallel_spans, image.stats.longest_span, seconds);
    std::cout << "against exact slerp along the spans:\n";
    print_errors("device shade", s.device_vs_exact);
    print_errors("device normal, 255|dN|", s.device_normal_vs_exact);
    if (!s.has_truth) return;
    std::cout << "against the analytic normal (truth):\n";
    print_errors("exact slerp", s.exact_vs_truth);
    print_errors("device", s.device_vs_truth);
    print_errors("linear + renormalisation", s.linear_renorm_vs_truth);
    print_errors("gouraud", s.gouraud_vs_truth);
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
    const DeviceConfig config = simulated_config(r, device);
    const render::Scene scene = render::make_scene(r.surface);
    const render::Phong phong = render::make_phong(r.specular_exp);
    output::OutputSet outputs;
    output::AtomicFile& csv = outputs.add(r.csv, "--csv");

    const auto start = std::chrono::steady_clock::now();
    render::RenderImage image;
    if (r.model == "ref") {
        image = render::rasterise(scene, r.size, phong, device);
    } else {
        tb::SimulatedSpans spans(device, config, r.model == "pin" ? tb::TlmTarget::pin_transactor : tb::TlmTarget::tlm_model);
        render::rasterise(scene, r.size, phong, spans);  // records the spans
        spans.simulate();
        image = render::rasterise(scene, r.size, phong, spans);
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const render::RenderSummary summary = render::summarize(image);
    render::write_render_csv(csv.stream(), image, header(args, r, device, phong, image, summary));
    outputs.commit();
    print_summary(r, image, summary, seconds);
    check_stdout("the summary");
    return 0;
}

}  // namespace normgen::cli
