#include <normgen/render/render_csv.hpp>

#include <cmath>
#include <cstdio>

namespace normgen::render {

namespace {
// Shades are reals: 6 decimals resolve a millionth of a shade LSB, far below any width's error.
void put(std::ostream& out, double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6f", value);
    out << text;
}
}  // namespace

void write_render_csv(std::ostream& out, const RenderImage& image, const HeaderKeys& keys) {
    explore::write_csv_header(out, "", render_csv_version, keys,
                              {"px", "py", "span_pixels", "span_t", "shade_truth", "shade_exact", "shade_device",
                               "shade_linear_renorm", "shade_gouraud", "err_shade8_lsb", "err_normal_shade8_lsb"});
    for (int y = 0; y < image.size; ++y)
        for (int x = 0; x < image.size; ++x) {
            const PixelSample& p = image.at(x, y);
            if (!p.covered) continue;
            out << x << ',' << y << ',' << p.span_pixels << ',' << p.span_t << ',';
            if (!std::isnan(p.truth)) put(out, p.truth);
            for (const double value :
                 {p.exact, p.device, p.linear_renorm, p.gouraud, std::fabs(p.device - p.exact), p.err_normal_shade8}) {
                out << ',';
                put(out, value);
            }
            out << '\n';
        }
}

}  // namespace normgen::render
