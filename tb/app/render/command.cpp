// `normgen render`: shaded surfaces through the device (docs/render.md). A scanline
// renderer draws a procedural surface with Phong shading; every span's normals come from the
// chosen form and widths, and every pixel is compared with exact slerp and the analytic normal.
// Its options: app/render/options.
#include "app/render/request.hpp"
#include "output/standard_output.hpp"

namespace normgen::cli {

int command_render(const Args& args) {
    Command c("normgen render",
              "Draws a procedural surface with Phong shading; every span's normals go through the device's\n"
              "set-up and recurrence at the chosen form and widths (docs/render.md).");
    tb::RenderOptions o;
    add_render_image_options(c, o);
    add_render_output_options(c, o);
    return c.run(args, [&] {
        tb::render_session(o, command_text("normgen render", args), output::report_stream(o.quiet));
        output::finish_standard_output("the summary");
        return 0;
    });
}

}  // namespace normgen::cli
