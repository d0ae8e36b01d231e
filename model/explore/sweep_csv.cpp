#include <normgen/explore/sweep_csv.hpp>

#include <iomanip>

#include <normgen/explore/depth_model.hpp>
#include <normgen/explore/gate_cost.hpp>

namespace normgen::explore {

const std::vector<std::string> summary_columns = {
    "form",          "width",          "cos_width",         "rounding",     "carry_in",
    "pixels",        "psi_deg",        "pair_seed",         "max_angle_deg", "rms_angle_deg",
    "max_err_lsb",   "max_err_shade8_lsb", "max_norm_err",  "first_pixel_over_threshold",
    "overflow_count", "multipliers",   "adders",            "register_bits", "table_bits",
    "cycles_per_normal", "pipeline_stages", "setup_normals", "cost_ge", "na", "nb",
    "depth_levels",  "clock_mhz",      "normals_per_s"};

const std::vector<std::string> per_pixel_columns = {
    "form",  "width",  "cos_width", "rounding", "carry_in",  "pixels",         "psi_deg",  "pair_seed", "t",
    "x_code", "y_code", "z_code",   "angle_deg", "err_lsb", "err_shade8_lsb", "norm_err", "overflow"};

void write_vector(std::ostream& out, const ref::Vec3& v) {
    out << std::setprecision(17) << v.x << ';' << v.y << ';' << v.z << std::setprecision(10);
}

namespace {
void write_header(std::ostream& out, const char* kind, const std::vector<std::string>& columns, const HeaderKeys& keys) {
    out << "# normgen sweep " << kind << " csv\n# csv_version=" << csv_version << '\n';
    for (const auto& [key, value] : keys) out << "# " << key << '=' << value << '\n';
    for (std::size_t i = 0; i < columns.size(); ++i) out << (i ? "," : "") << columns[i];
    out << '\n';
}

// The grid coordinates of a row; an axis the form does not use is left empty.
void write_point(std::ostream& out, const LinePoint& line, const FormPoint& point) {
    const Form& f = *point.form;
    out << f.name() << ',' << point.arith.width << ',';
    if (f.uses_cos_width()) out << point.arith.cos_width;
    out << ',';
    if (f.uses_rounding()) out << ref::to_string(point.arith.rounding);
    out << ',';
    if (f.uses_carry_in()) out << point.arith.carry_in;
    out << ',' << line.pixels << ',' << line.psi_deg << ',';
    if (line.pair_seed) out << *line.pair_seed;
}

template <typename RowWriter>
void for_each_row(const std::vector<LinePoint>& lines, const std::vector<FormPoint>& points,
                  const std::vector<SweepResult>& results, long long first_index, RowWriter write_row) {
    for (std::size_t k = 0; k < results.size(); ++k) {
        const std::size_t i = static_cast<std::size_t>(first_index) + k;
        write_row(lines[i % lines.size()], points[i / lines.size()], results[k]);
    }
}
}  // namespace

void write_summary_csv(std::ostream& out, const std::vector<LinePoint>& lines, const std::vector<FormPoint>& points,
                       const std::vector<SweepResult>& results, const HeaderKeys& keys, long long first_index) {
    write_header(out, "summary", summary_columns, keys);
    out << std::setprecision(10);
    for_each_row(lines, points, results, first_index, [&](const LinePoint& line, const FormPoint& point, const SweepResult& r) {
        const LineSummary& s = r.summary;
        const Cost& c = r.cost;
        write_point(out, line, point);
        out << ',' << s.max_angle_deg << ',' << s.rms_angle_deg << ',' << s.max_err_lsb << ',' << s.max_err_shade8_lsb
            << ',' << s.max_norm_err << ',' << s.first_pixel_over_threshold << ',' << s.overflow_count << ','
            << c.multipliers << ',' << c.adders << ',' << c.register_bits << ',' << c.table_bits << ','
            << c.cycles_per_normal << ',' << c.pipeline_stages << ',' << c.setup_normals << ',' << cost_ge(c) << ',';
        write_vector(out, line.na);
        out << ',';
        write_vector(out, line.nb);
        const Throughput rate = throughput(c);
        out << ',' << rate.depth_levels << ',' << rate.clock_mhz << ',' << rate.normals_per_s << '\n';
    });
}

void write_per_pixel_csv(std::ostream& out, const std::vector<LinePoint>& lines, const std::vector<FormPoint>& points,
                         const std::vector<SweepResult>& results, const HeaderKeys& keys, long long first_index) {
    write_header(out, "per-pixel", per_pixel_columns, keys);
    out << std::setprecision(10);
    for_each_row(lines, points, results, first_index, [&](const LinePoint& line, const FormPoint& point, const SweepResult& r) {
        for (const PixelTrace& px : r.trace) {
            write_point(out, line, point);
            out << ',' << px.t << ',' << px.code[0] << ',' << px.code[1] << ',' << px.code[2] << ',' << px.angle_deg
                << ',' << px.err_lsb << ',' << px.err_shade8_lsb << ',' << px.norm_err << ',' << (px.overflow ? 1 : 0)
                << '\n';
        }
    });
}

}  // namespace normgen::explore
