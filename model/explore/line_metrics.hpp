#pragma once
// Accuracy of one line of W-bit normals against the ideal slerp (docs/exploration.md,
// "Metrics"). `add` is inline and allocation-free: it is the sweep's inner loop. The per-pixel
// quantities are kept in forms that need no libm call (squared distances; squared angles from
// angle_squared.hpp, the lane engine's too) and converted once in summary().
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include <normgen/explore/angle_squared.hpp>
#include <normgen/ref/fixed_point.hpp>
#include <normgen/ref/reference_line.hpp>
#include <normgen/explore/ideal_line.hpp>

namespace normgen::explore {

struct LineSummary {
    double max_angle_deg = 0;
    double rms_angle_deg = 0;
    double max_err_lsb = 0;          // max over pixels and components of |N_i - ideal_i|, LSB of W
    double max_err_shade8_lsb = 0;   // max over pixels of 255 |N - ideal|
    double max_norm_err = 0;         // max over pixels of | |N| - 1 |
    long long first_pixel_over_threshold = -1;  // first t with shade8 error > threshold; -1 never
    long long overflow_count = 0;    // pixels whose normal was wrapped by a register overflow
    long long pixels = 0;            // pixels measured
};

struct PixelTrace {
    long long t;
    std::array<ref::code_t, 3> code;
    double angle_deg, err_lsb, err_shade8_lsb, norm_err;
    bool overflow;
};

// The per-pixel extremes and sums a line's summary is made of, accumulated in pixel order.
struct MetricTotals {
    double max_component = 0, max_dist2 = 0, min_g2 = std::numeric_limits<double>::infinity(), max_g2 = 0,
           max_theta2 = 0, sum_theta2 = 0;
    long long first_over = -1, count = 0, overflow_count = 0;
};
// The summary of those totals for normals with 2^-frac_bits = 1 / inv_lsb (LineMetrics and the lane engine).
LineSummary summarise(const MetricTotals& m, double inv_lsb);

class LineMetrics {
public:
    // frac_bits of the normals measured; threshold in 8-bit shade LSB; trace, if given, gets one
    // entry per pixel (the slow path, for per-pixel CSVs and tests).
    LineMetrics(const IdealLine& ideal, int frac_bits, double threshold_shade8,
                std::vector<PixelTrace>* trace = nullptr);

    void add(long long t, const std::array<ref::code_t, 3>& code, bool overflow) {
        const IdealNormal& i = ideal_[t];
        const double gx = static_cast<double>(code[0]) * lsb_;
        const double gy = static_cast<double>(code[1]) * lsb_;
        const double gz = static_cast<double>(code[2]) * lsb_;
        const double dx = gx - i.x, dy = gy - i.y, dz = gz - i.z;
        const double component = std::max(std::fabs(dx), std::max(std::fabs(dy), std::fabs(dz)));
        const double dist2 = dx * dx + dy * dy + dz * dz;
        const double g2 = gx * gx + gy * gy + gz * gz;
        const double cx = gy * i.z - gz * i.y, cy = gz * i.x - gx * i.z, cz = gx * i.y - gy * i.x;
        const double theta2 = angle_squared(cx * cx + cy * cy + cz * cz, gx * i.x + gy * i.y + gz * i.z, g2, i.norm2);
        MetricTotals& m = totals_;
        m.max_component = std::max(m.max_component, component);
        m.max_dist2 = std::max(m.max_dist2, dist2);
        if (m.first_over < 0 && dist2 > threshold_dist2_) m.first_over = t;
        m.min_g2 = std::min(m.min_g2, g2);
        m.max_g2 = std::max(m.max_g2, g2);
        m.max_theta2 = std::max(m.max_theta2, theta2);
        m.sum_theta2 += theta2;
        ++m.count;
        m.overflow_count += overflow ? 1 : 0;
        if (trace_) record(t, code, overflow, component, dist2, g2, theta2);
    }

    LineSummary summary() const { return summarise(totals_, inv_lsb_); }

private:
    void record(long long t, const std::array<ref::code_t, 3>& code, bool overflow, double component, double dist2,
                double g2, double theta2);

    const IdealLine& ideal_;
    double lsb_, inv_lsb_;
    double threshold_dist2_;
    std::vector<PixelTrace>* trace_;
    MetricTotals totals_;
};

}  // namespace normgen::explore
