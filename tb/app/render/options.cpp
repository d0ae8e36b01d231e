#include "app/render/options.hpp"

#include "app/common/device_options.hpp"
#include <normgen/explore/form_registry.hpp>

namespace normgen::cli {

namespace {
const ref::ArithConfig corrected{24, 24, ref::Rounding::nearest, 1};  // the corrected device at its default widths

// The declarations, built on first use: the form and surface lists are the model library's.
struct RenderDeclarations {
    TextOption surface{"--surface", "SURFACE", render::surface_names_help};
    IntegerOption size{"--size",    "PX", "image width and height, pixels", tb::min_render_size, tb::max_render_size,
                       std::nullopt};
    TextOption form{"--form", "FORM", std::string("form computing the spans: ") + explore::form_names_help, "patent"};
    IntegerOption width{"--width", "W", "normal registers, bits", ref::min_width, ref::max_width, corrected.width};
    IntegerOption cos_width{
        "--cos-width",      "C", "register 13 (or the form's C axis), bits", ref::min_width, ref::max_width,
        corrected.cos_width};
    TextOption rounding{"--rounding", "truncate|nearest", "product cuts", ref::to_string(corrected.rounding)};
    IntegerOption carry_in{"--carry-in",      "0|1", "adders 1/5/9: 0 (patent literal) or 1 (corrected)", 0, 1,
                           corrected.carry_in};
    NumberOption specular_exp{"--specular-exp", "E", "Phong specular exponent", 1, 1000, tb::Lower::closed, 20};
    TextOption model{"--model", "ref|tlm|pin",
                     "ref (reference arithmetic), tlm (the TLM model) or pin (the pin-level model behind the "
                     "TLM-to-pin transactor): one span a line, patent form, --size up to " +
                         std::to_string(tb::max_simulated_size),
                     "ref"};
    TextOption csv{"--csv", "FILE", "per-pixel CSV (docs/render.md)"};
    FlagOption quiet{"--quiet", "no summary on standard output, no 'wrote FILE' line; errors and the exit code stay"};
};

const RenderDeclarations& declared() {
    static const RenderDeclarations d;
    return d;
}
}  // namespace

void add_render_image_options(Command& c, tb::RenderOptions& o) {
    const RenderDeclarations& d = declared();
    c.add(d.surface, o.surface)->required();
    c.add(d.size, o.size)->required();
    c.add(d.form, o.form);
    c.add(d.width, o.width);
    c.add(d.cos_width, o.cos_width);
    c.add(d.rounding, o.rounding);
    c.add(d.carry_in, o.carry_in);
    c.add(d.specular_exp, o.specular_exp);
}

void add_render_output_options(Command& c, tb::RenderOptions& o) {
    const RenderDeclarations& d = declared();
    c.add(d.model, o.model);
    c.add(d.csv, o.csv)->required();
    c.add(d.quiet, o.quiet);
}

}  // namespace normgen::cli

namespace normgen::tb {

RenderImageRequest render_image_request(const RenderOptions& o) {
    const cli::RenderDeclarations& d = cli::declared();
    const int size = static_cast<int>(*o.size);  // required
    const render::Phong phong = render::make_phong(d.specular_exp.read(o.specular_exp));
    ref::ArithConfig arith;
    arith.width = static_cast<int>(d.width.read(o.width));
    arith.cos_width = static_cast<int>(d.cos_width.read(o.cos_width));
    arith.carry_in = static_cast<int>(d.carry_in.read(o.carry_in));
    arith.rounding = ref::parse_rounding(d.rounding.read(o.rounding));
    auto device = std::make_unique<render::SpanDevice>(explore::make_form(d.form.read(o.form), "--form"), arith);
    render::Scene scene = render::make_scene(*o.surface);  // required
    return {*o.surface, size, arith, std::move(device), phong, std::move(scene)};
}

std::string render_model(const RenderOptions& o) { return cli::declared().model.read(o.model); }

}  // namespace normgen::tb
