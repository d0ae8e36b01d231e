// normgen.render: `normgen render --model ref`'s options read by the command's own declarations
// (tb/app/render/options.cpp),
// the image rasterised with the GIL released, every pixel's shades as size x size arrays (NaN, 0
// where no span drew), and the figures of its summary.
#include <cmath>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "app/python/options.hpp"
#include "app/render/options.hpp"
#include <normgen/explore/form_registry.hpp>
#include <normgen/render/rasteriser.hpp>
#include <normgen/render/render_summary.hpp>
#include <normgen/render/scene.hpp>
#include <normgen/render/shading.hpp>
#include <normgen/render/span_device.hpp>

namespace py = pybind11;

namespace normgen::python {

namespace {
py::dict errors(const render::MethodErrors& e) { return py::dict(py::arg("max") = e.max, py::arg("mean") = e.mean); }

py::dict render_of(const tb::RenderOptions& o) {
    const tb::RenderImageRequest request = tb::render_image_request(o);
    const int size = request.size;
    const ref::ArithConfig& arith = request.arith;
    const render::SpanDevice& device = *request.device;
    const render::Scene& scene = request.scene;
    const render::Phong& phong = request.phong;

    render::RenderImage image;
    render::RenderSummary summary;
    const std::size_t pixels = static_cast<std::size_t>(size) * static_cast<std::size_t>(size);
    py::array_t<bool> covered(pixels);
    py::array_t<std::int64_t> span_pixels(pixels), span_t(pixels);
    py::array_t<double> truth(pixels), exact(pixels), shade(pixels), renorm(pixels), gouraud(pixels), err(pixels),
        err_normal(pixels);
    {
        py::gil_scoped_release unlocked;
        image = render::rasterise(scene, size, phong, device);
        summary = render::summarize(image);
        bool* c = covered.mutable_data();
        std::int64_t *sp = span_pixels.mutable_data(), *st = span_t.mutable_data();
        double *tr = truth.mutable_data(), *ex = exact.mutable_data(), *dv = shade.mutable_data(),
               *lr = renorm.mutable_data(), *gr = gouraud.mutable_data(), *e = err.mutable_data(),
               *en = err_normal.mutable_data();
        for (std::size_t k = 0; k < pixels; ++k) {
            const render::PixelSample& p = image.pixels[k];
            c[k] = p.covered;
            sp[k] = p.covered ? p.span_pixels : 0;
            st[k] = p.covered ? p.span_t : 0;
            tr[k] = p.covered ? p.truth : NAN;
            ex[k] = p.covered ? p.exact : NAN;
            dv[k] = p.covered ? p.device : NAN;
            lr[k] = p.covered ? p.linear_renorm : NAN;
            gr[k] = p.covered ? p.gouraud : NAN;
            e[k] = p.covered ? std::fabs(p.device - p.exact) : NAN;  // the CSV's err_shade8_lsb
            en[k] = p.covered ? p.err_normal_shade8 : NAN;
        }
    }
    const std::vector<py::ssize_t> shape{size, size};
    py::dict images;
    images["covered"] = covered.reshape(shape);
    images["span_pixels"] = span_pixels.reshape(shape);
    images["span_t"] = span_t.reshape(shape);
    images["shade_truth"] = truth.reshape(shape);
    images["shade_exact"] = exact.reshape(shape);
    images["shade_device"] = shade.reshape(shape);
    images["shade_linear_renorm"] = renorm.reshape(shape);
    images["shade_gouraud"] = gouraud.reshape(shape);
    images["err_shade8_lsb"] = err.reshape(shape);
    images["err_normal_shade8_lsb"] = err_normal.reshape(shape);

    const explore::Form& form = device.form();
    py::dict info;
    info["surface"] = scene.name;
    info["size"] = size;
    info["form"] = form.name();
    info["width"] = arith.width;
    info["cos_width"] = form.uses_cos_width() ? py::object(py::int_(arith.cos_width)) : py::object(py::none());
    info["rounding"] =
        form.uses_rounding() ? py::object(py::str(ref::to_string(arith.rounding))) : py::object(py::none());
    info["carry_in"] = form.uses_carry_in() ? py::object(py::int_(arith.carry_in)) : py::object(py::none());
    info["specular_exp"] = phong.exponent;
    info["covered_pixels"] = summary.covered_pixels;
    info["triangles"] = image.stats.triangles;
    info["spans"] = image.stats.spans;
    info["short_spans"] = image.stats.short_spans;
    info["antiparallel_triangles"] = image.stats.antiparallel_triangles;
    info["antiparallel_spans"] = image.stats.antiparallel_spans;
    info["longest_span"] = image.stats.longest_span;
    info["has_truth"] = summary.has_truth;
    info["device_vs_exact"] = errors(summary.device_vs_exact);
    info["device_normal_vs_exact"] = errors(summary.device_normal_vs_exact);
    if (summary.has_truth) {
        info["exact_vs_truth"] = errors(summary.exact_vs_truth);
        info["device_vs_truth"] = errors(summary.device_vs_truth);
        info["linear_renorm_vs_truth"] = errors(summary.linear_renorm_vs_truth);
        info["gouraud_vs_truth"] = errors(summary.gouraud_vs_truth);
    }
    return py::dict(py::arg("images") = images, py::arg("info") = info);
}

py::dict render_image(const py::dict& given) {
    tb::RenderOptions o;
    cli::Command c("normgen render", "");
    cli::add_render_image_options(c, o);
    c.parse(command_line_of(given));
    return c.telling([&] { return render_of(o); });
}
}  // namespace

void bind_render(py::module_& m) {
    m.def("_render", &render_image, "`normgen render --model ref` as arrays and its summary.");
    m.def(
        "_check_form", [](const std::string& spec) { explore::make_form(spec, "--form"); },
        "ValueError unless `spec` is a form.");
}

}  // namespace normgen::python
