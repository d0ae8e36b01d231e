#include <normgen/explore/line_metrics.hpp>

namespace normgen::explore {

namespace {
constexpr double degrees_per_radian = 180.0 / 3.14159265358979323846;

double norm_error(double g2_min, double g2_max) {
    return std::max(std::fabs(std::sqrt(g2_min) - 1.0), std::fabs(std::sqrt(g2_max) - 1.0));
}
}  // namespace

double angle_squared_general(double cross2, double dot, double g2) { return angle_squared_atan(cross2, dot, g2); }

LineMetrics::LineMetrics(const IdealLine& ideal, int frac_bits, double threshold_shade8, std::vector<PixelTrace>* trace)
    : ideal_(ideal),
      lsb_(std::ldexp(1.0, -frac_bits)),
      inv_lsb_(std::ldexp(1.0, frac_bits)),
      threshold_dist2_((threshold_shade8 / ref::shade8_levels) * (threshold_shade8 / ref::shade8_levels)),
      trace_(trace) {}

void LineMetrics::record(long long t, const std::array<ref::code_t, 3>& code, bool overflow, double component,
                         double dist2, double g2, double theta2) {
    trace_->push_back({t, code, std::sqrt(theta2) * degrees_per_radian, component * inv_lsb_,
                       ref::shade8_levels * std::sqrt(dist2), std::sqrt(g2) - 1.0, overflow});
}

LineSummary summarise(const MetricTotals& m, double inv_lsb) {
    LineSummary s;
    s.pixels = m.count;
    if (m.count == 0) return s;
    s.max_angle_deg = std::sqrt(m.max_theta2) * degrees_per_radian;
    s.rms_angle_deg = std::sqrt(m.sum_theta2 / static_cast<double>(m.count)) * degrees_per_radian;
    s.max_err_lsb = m.max_component * inv_lsb;
    s.max_err_shade8_lsb = ref::shade8_levels * std::sqrt(m.max_dist2);
    s.max_norm_err = norm_error(m.min_g2, m.max_g2);
    s.first_pixel_over_threshold = m.first_over;
    s.overflow_count = m.overflow_count;
    return s;
}

}  // namespace normgen::explore
