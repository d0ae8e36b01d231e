#include <normgen/explore/sweep_csv.hpp>

#include <iomanip>

#include <normgen/explore/depth_model.hpp>
#include <normgen/explore/gate_cost.hpp>

namespace normgen::explore {

const std::vector<std::string> summary_columns = {"form",
                                                  "width",
                                                  "cos_width",
                                                  "rounding",
                                                  "carry_in",
                                                  "pixels",
                                                  "psi_deg",
                                                  "pair_seed",
                                                  "max_angle_deg",
                                                  "rms_angle_deg",
                                                  "max_err_lsb",
                                                  "max_err_shade8_lsb",
                                                  "max_norm_err",
                                                  "first_pixel_over_threshold",
                                                  "overflow_count",
                                                  "multipliers",
                                                  "adders",
                                                  "register_bits",
                                                  "table_bits",
                                                  "cycles_per_normal",
                                                  "pipeline_stages",
                                                  "setup_normals",
                                                  "cost_ge",
                                                  "na",
                                                  "nb",
                                                  "depth_levels",
                                                  "clock_mhz",
                                                  "normals_per_s"};

const std::vector<std::string> per_pixel_columns = {
    "form",   "width",  "cos_width", "rounding",  "carry_in", "pixels",         "psi_deg",  "pair_seed", "t",
    "x_code", "y_code", "z_code",    "angle_deg", "err_lsb",  "err_shade8_lsb", "norm_err", "overflow"};

namespace {
// The grid coordinates of a row; an axis the form does not use is left empty.
void write_point(std::ostream& out, const LinePoint& line, const FormPoint& point) {
    out << point.form->name() << ',';
    write_config_cells(out, *point.form, point.arith);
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
    write_csv_header(out, "normgen sweep summary csv", csv_version, keys, summary_columns);
    out << std::setprecision(10);
    for_each_row(lines, points, results, first_index,
                 [&](const LinePoint& line, const FormPoint& point, const SweepResult& r) {
                     const LineSummary& s = r.summary;
                     const Cost& c = r.cost;
                     write_point(out, line, point);
                     out << ',' << s.max_angle_deg << ',' << s.rms_angle_deg << ',' << s.max_err_lsb << ','
                         << s.max_err_shade8_lsb << ',' << s.max_norm_err << ',' << s.first_pixel_over_threshold << ','
                         << s.overflow_count << ',' << c.multipliers << ',' << c.adders << ',' << c.register_bits << ','
                         << c.table_bits << ',' << c.cycles_per_normal << ',' << c.pipeline_stages << ','
                         << c.setup_normals << ',' << cost_ge(c) << ',';
                     write_vector(out, line.na);
                     out << ',';
                     write_vector(out, line.nb);
                     const Throughput rate = throughput(c);
                     out << ',' << rate.depth_levels << ',' << rate.clock_mhz << ',' << rate.normals_per_s << '\n';
                 });
}

void write_per_pixel_csv(std::ostream& out, const std::vector<LinePoint>& lines, const std::vector<FormPoint>& points,
                         const std::vector<SweepResult>& results, const HeaderKeys& keys, long long first_index) {
    write_csv_header(out, "normgen sweep per-pixel csv", csv_version, keys, per_pixel_columns);
    out << std::setprecision(10);
    for_each_row(lines, points, results, first_index,
                 [&](const LinePoint& line, const FormPoint& point, const SweepResult& r) {
                     for (const PixelTrace& px : r.trace) {
                         write_point(out, line, point);
                         out << ',' << px.t << ',' << px.code[0] << ',' << px.code[1] << ',' << px.code[2] << ','
                             << px.angle_deg << ',' << px.err_lsb << ',' << px.err_shade8_lsb << ',' << px.norm_err
                             << ',' << (px.overflow ? 1 : 0) << '\n';
                     }
                 });
}

}  // namespace normgen::explore
