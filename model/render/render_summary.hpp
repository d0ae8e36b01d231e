#pragma once
// The image's errors in one place: every method against the two references (docs/render.md).
#include <normgen/render/render_image.hpp>

namespace normgen::render {

struct MethodErrors {
    double max = 0, mean = 0;  // 8-bit shade LSB, over the covered pixels
};

struct RenderSummary {
    long long covered_pixels = 0;
    bool has_truth = false;
    MethodErrors device_vs_exact;         // what the widths cost
    MethodErrors device_normal_vs_exact;  // 255 |N_device - N_exact|, any light
    MethodErrors device_vs_truth, exact_vs_truth, linear_renorm_vs_truth, gouraud_vs_truth;  // if has_truth
};

RenderSummary summarize(const RenderImage& image);

}  // namespace normgen::render
