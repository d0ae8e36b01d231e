#include "app/render/session.hpp"

#include <chrono>
#include <cstdio>

#include "app/common/field_text.hpp"
#include "output/output_set.hpp"
#include <normgen/render/rasteriser.hpp>
#include <normgen/render/render_csv.hpp>
#include <normgen/render/render_summary.hpp>
#include "app/render/simulated_spans.hpp"

namespace normgen::tb {

namespace {
std::string vec(ref::Vec3 v) { return real_text(v.x) + ";" + real_text(v.y) + ";" + real_text(v.z); }

render::HeaderKeys header(const RenderRequest& r, const render::SpanDevice& device, const render::Phong& phong,
                          const render::RenderImage& image, const render::RenderSummary& summary) {
    const explore::Form& form = device.form();
    const ref::ArithConfig& arith = r.config.arith;
    const auto if_used = [](bool used, const std::string& value) { return used ? value : std::string(); };
    return {{"command", r.command_line},
            {"surface", r.surface},
            {"size", std::to_string(r.size)},
            {"model", r.model ? to_string(*r.model) : "ref"},
            {"form", form.name()},
            {"width", std::to_string(arith.width)},
            {"cos_width", if_used(form.uses_cos_width(), std::to_string(arith.cos_width))},
            {"rounding", if_used(form.uses_rounding(), r.rounding)},
            {"carry_in", if_used(form.uses_carry_in(), std::to_string(arith.carry_in))},
            {"specular_exp", real_text(phong.exponent)},
            {"ambient", real_text(phong.ambient)},
            {"diffuse", real_text(phong.diffuse)},
            {"specular", real_text(phong.specular)},
            {"light", vec(phong.light)},
            {"viewer", vec(phong.viewer)},
            {"truth", summary.has_truth ? "analytic normal" : "none (a mesh)"},
            {"covered_pixels", std::to_string(summary.covered_pixels)},
            {"triangles", std::to_string(image.stats.triangles)},
            {"spans", std::to_string(image.stats.spans)},
            {"short_spans", std::to_string(image.stats.short_spans)},
            {"antiparallel_triangles", std::to_string(image.stats.antiparallel_triangles)},
            {"antiparallel_spans", std::to_string(image.stats.antiparallel_spans)},
            {"max_err_shade8_lsb", real_text(summary.device_vs_exact.max)},
            {"shade8_lsb", "shades are 255*I of the Phong intensity I, as reals"}};
}

// printf-style formatting onto `out`, so a failed write of it is seen where it is checked.
template <typename... Values>
void print(std::ostream& out, const char* format, Values... values) {
    char text[256];
    std::snprintf(text, sizeof text, format, values...);
    out << text;
}

void print_errors(std::ostream& out, const char* name, const render::MethodErrors& e) {
    print(out, "  %-28s max %9.4f  mean %9.4f shade LSB\n", name, e.max, e.mean);
}

void print_summary(std::ostream& out, const RenderRequest& r, const render::RenderImage& image,
                   const render::RenderSummary& s, double seconds) {
    print(out, "%s %dx%d: %lld pixels, %lld spans (%lld shorter than 3, %lld antiparallel), longest %lld, %.3f s\n",
          r.surface.c_str(), r.size, r.size, s.covered_pixels, image.stats.spans, image.stats.short_spans,
          image.stats.antiparallel_spans, image.stats.longest_span, seconds);
    out << "against exact slerp along the spans:\n";
    print_errors(out, "device shade", s.device_vs_exact);
    print_errors(out, "device normal, 255|dN|", s.device_normal_vs_exact);
    if (!s.has_truth) return;
    out << "against the analytic normal (truth):\n";
    print_errors(out, "exact slerp", s.exact_vs_truth);
    print_errors(out, "device", s.device_vs_truth);
    print_errors(out, "linear + renormalisation", s.linear_renorm_vs_truth);
    print_errors(out, "gouraud", s.gouraud_vs_truth);
}
}  // namespace

void render_session(const RenderRequest& r, const render::SpanDevice& device, std::ostream& out) {
    const render::Scene scene = render::make_scene(r.surface);
    const render::Phong phong = render::make_phong(r.specular_exp);
    output::OutputSet outputs;
    output::AtomicFile& csv = outputs.add(r.csv_path, r.csv_name);

    const auto start = std::chrono::steady_clock::now();
    render::RenderImage image;
    if (!r.model) {
        image = render::rasterise(scene, r.size, phong, device);
    } else {
        SimulatedSpans spans(device, r.config,
                             *r.model == Model::pin ? TlmTarget::pin_transactor : TlmTarget::tlm_model);
        render::rasterise(scene, r.size, phong, spans);  // records the spans
        spans.simulate();
        image = render::rasterise(scene, r.size, phong, spans);
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const render::RenderSummary summary = render::summarize(image);
    render::write_render_csv(csv.stream(), image, header(r, device, phong, image, summary));
    print_summary(out, r, image, summary, seconds);  // before the commit, which checks standard output
    outputs.commit();
}

}  // namespace normgen::tb
