#pragma once
// What the renderer leaves at each pixel: the shade of every method (8-bit units, reals 0..255),
// and how the pixel's span went through the device.
#include <cmath>
#include <vector>

namespace normgen::render {

struct PixelSample {
    bool covered = false;
    double depth = -INFINITY;
    long long span_pixels = 0;  // n of the span that drew it
    long long span_t = 0;       // its pixel index t in that span, 0 .. n-1
    double truth = NAN;         // analytic normal of the surface (NaN without one)
    double exact = 0;           // exact slerp along the span, of the exact edge normals
    double device = 0;          // the device's normal along the span
    double linear_renorm = 0;   // Phong's method: linear along edges and span, renormalised per pixel
    double gouraud = 0;         // shades at the vertices, interpolated linearly
    double err_normal_shade8 = 0;  // 255 |N_device - N_exact|, the sweep's metric (any light)
};

struct RenderStats {
    long long triangles = 0, culled_triangles = 0;
    long long antiparallel_triangles = 0;  // two vertex normals nearly antiparallel: no slerp edge, not drawn
    long long spans = 0;
    long long short_spans = 0;         // n < 3: set-up normals only, no recurrence
    long long antiparallel_spans = 0;  // ends nearly antiparallel: not drawn (no great circle)
    long long longest_span = 0;
    long long pixels_drawn = 0;        // sum of the spans' n: the covered pixels again where nothing overlaps
};

struct RenderImage {
    int size = 0;
    std::vector<PixelSample> pixels;  // row-major, row 0 at the top
    RenderStats stats;

    PixelSample& at(int x, int y) { return pixels[static_cast<std::size_t>(y) * size + x]; }
    const PixelSample& at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * size + x]; }
};

}  // namespace normgen::render
