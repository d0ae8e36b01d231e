#include <normgen/render/render_summary.hpp>

#include <algorithm>
#include <cmath>

namespace normgen::render {

namespace {
class Accumulator {
public:
    void add(double error) {
        max_ = std::max(max_, error);
        sum_ += error;
        ++count_;
    }
    MethodErrors result() const { return {max_, count_ ? sum_ / static_cast<double>(count_) : 0}; }

private:
    double max_ = 0, sum_ = 0;
    long long count_ = 0;
};
}  // namespace

RenderSummary summarize(const RenderImage& image) {
    RenderSummary summary;
    Accumulator device, device_normal, device_truth, exact_truth, linear_truth, gouraud_truth;
    for (const PixelSample& p : image.pixels) {
        if (!p.covered) continue;
        ++summary.covered_pixels;
        device.add(std::fabs(p.device - p.exact));
        device_normal.add(p.err_normal_shade8);
        if (std::isnan(p.truth)) continue;
        summary.has_truth = true;
        device_truth.add(std::fabs(p.device - p.truth));
        exact_truth.add(std::fabs(p.exact - p.truth));
        linear_truth.add(std::fabs(p.linear_renorm - p.truth));
        gouraud_truth.add(std::fabs(p.gouraud - p.truth));
    }
    summary.device_vs_exact = device.result();
    summary.device_normal_vs_exact = device_normal.result();
    summary.device_vs_truth = device_truth.result();
    summary.exact_vs_truth = exact_truth.result();
    summary.linear_renorm_vs_truth = linear_truth.result();
    summary.gouraud_vs_truth = gouraud_truth.result();
    return summary;
}

}  // namespace normgen::render
