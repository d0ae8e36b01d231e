#include <normgen/ref/line_record.hpp>

#include <algorithm>
#include <cmath>

namespace normgen::ref {

namespace {
PixelRow row(long long t, const std::array<code_t, 3>& code, const DeviceConfig& c, const LineSetup& s) {
    PixelRow r;
    r.t = t;
    r.code = code;
    r.ideal = s.ideal(t);
    r.error = measure_error(code, r.ideal, c.arith);
    r.shade8 = shade8_levels * norm(decode_normal(code, c.arith) - r.ideal);
    r.in_line = t < s.pixels;
    return r;
}

template <typename F>
double max_over(const LineRecord& rec, F f) {
    double worst = 0;
    for (const auto& r : rec.rows)
        if (r.t >= 2 && r.in_line) worst = std::max(worst, f(r));
    return worst;
}
}  // namespace

std::string overflow_blocks(const std::array<OverflowFlags, 3>& flags, char separator) {
    static const char* const multipliers[3] = {"multiplier_2", "multiplier_6", "multiplier_10"};
    static const char* const adders[3] = {"adder_1", "adder_5", "adder_9"};
    std::string blocks;
    auto add = [&](const char* name) {
        if (!blocks.empty()) blocks += separator;
        blocks += name;
    };
    for (int i = 0; i < 3; ++i) {
        if (flags[i].product) add(multipliers[i]);
        if (flags[i].adder) add(adders[i]);
    }
    return blocks;
}

LineRecord make_record(const std::string& model, const DeviceConfig& config, const LineSetup& setup,
                       const std::vector<ReferenceNormal>& strobes) {
    LineRecord rec{model, config, setup, {}, false, {}};
    rec.rows.reserve(strobes.size() + 2);
    rec.rows.push_back(row(0, setup.n0, config, setup));
    rec.rows.push_back(row(1, setup.n1, config, setup));
    for (const auto& s : strobes) rec.rows.push_back(make_row(config, setup, s));
    return rec;
}

PixelRow make_row(const DeviceConfig& config, const LineSetup& setup, const ReferenceNormal& s) {
    PixelRow r = row(s.t, s.code, config, setup);
    r.overflow = s.overflow;
    for (const auto& f : s.overflow) r.result_overflow |= f.result;
    return r;
}

void LineStats::add(const PixelRow& r) {
    overflows += r.result_overflow;
    if (r.t < 2 || !r.in_line) return;
    max_angle_deg = std::max(max_angle_deg, r.error.angle_deg);
    max_lsb = std::max(max_lsb, r.error.max_lsb);
    if (r.shade8 > max_shade8 || max_shade8_t < 0) max_shade8 = r.shade8, max_shade8_t = r.t;
    max_norm_error = std::max(max_norm_error, std::fabs(r.error.norm_error));
    sum_angle2 += r.error.angle_deg * r.error.angle_deg;
    ++in_line;
}

double LineRecord::max_angle_deg() const {
    return summarised ? stats.max_angle_deg : max_over(*this, [](const PixelRow& r) { return r.error.angle_deg; });
}
double LineRecord::max_shade8() const {
    return summarised ? stats.max_shade8 : max_over(*this, [](const PixelRow& r) { return r.shade8; });
}
long long LineRecord::max_shade8_t() const {
    if (summarised) return stats.max_shade8_t;
    LineStats s;
    for (const auto& r : rows) s.add(r);
    return s.max_shade8_t;
}
double LineRecord::max_lsb() const {
    return summarised ? stats.max_lsb : max_over(*this, [](const PixelRow& r) { return r.error.max_lsb; });
}
double LineRecord::max_norm_error() const {
    return summarised ? stats.max_norm_error
                      : max_over(*this, [](const PixelRow& r) { return std::fabs(r.error.norm_error); });
}

double LineRecord::rms_angle_deg() const {
    if (summarised) return stats.in_line ? std::sqrt(stats.sum_angle2 / static_cast<double>(stats.in_line)) : 0.0;
    double sum = 0;
    long long count = 0;
    for (const auto& r : rows)
        if (r.t >= 2 && r.in_line) {
            sum += r.error.angle_deg * r.error.angle_deg;
            ++count;
        }
    return count ? std::sqrt(sum / static_cast<double>(count)) : 0.0;
}

long long LineRecord::overflow_count() const {
    if (summarised) return stats.overflows;
    return std::count_if(rows.begin(), rows.end(), [](const PixelRow& r) { return r.result_overflow; });
}

}  // namespace normgen::ref
