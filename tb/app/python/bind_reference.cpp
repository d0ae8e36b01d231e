// normgen.DeviceConfig and normgen.reference_line: `normgen ref`'s device and line options through
// the CLI's parsers, the line through the reference arithmetic, its per-pixel CSV as columns.
#include <sstream>

#include <pybind11/pybind11.h>

#include "app/python/columns.hpp"
#include "app/python/options.hpp"
#include <normgen/ref/reference_line.hpp>
#include "report/csv_writer.hpp"
#include "app/common/device_request.hpp"

namespace py = pybind11;

namespace normgen::python {

namespace {
// The configuration's `# key=value` header, as the CSVs carry it, and the longest line it draws.
py::dict device_config(const py::dict& given) {
    tb::DeviceOptions o;
    cli::Command c("normgen ref", "");
    cli::add_device_options(c, o);
    c.parse(command_line_of(given));
    const DeviceConfig config = c.telling([&] { return tb::device_config(o); });
    py::dict keys;
    for (const auto& [key, value] : config.describe()) keys[py::str(key)] = py::str(value);
    keys["max_pixels"] = py::str(std::to_string(config.max_pixels()));
    return keys;
}

py::dict reference_line(const py::dict& given) {
    tb::DeviceOptions device;
    tb::LineOptions line;
    tb::SetupOptions setup_options;
    std::optional<std::string> lines;
    cli::Command c("normgen ref", "");
    cli::add_device_options(c, device);
    cli::add_line_options(c, line);
    cli::add_setup_options(c, setup_options);
    c.add(cli::lines_file_option, lines);
    c.parse(command_line_of(given));
    const DeviceConfig config = c.telling([&] { return tb::device_config(device); });
    const ref::LineSetup setup = c.telling(
        [&] { return tb::line_setups(line, setup_options, lines, config, tb::line_request(line, config)).front(); });
    ref::LineRecord record;
    {
        py::gil_scoped_release unlocked;
        const long long strobes = config.variant.strobes_per_line(setup.pixels);
        record = ref::make_record("ref", config, setup, ref::reference_line(setup, config.arith, strobes));
    }
    const std::size_t rows = record.rows.size();
    const int w = config.arith.width;
    std::vector<std::int64_t> t(rows), overflow(rows), in_line(rows);
    std::vector<std::int64_t> code[3] = {std::vector<std::int64_t>(rows), std::vector<std::int64_t>(rows),
                                         std::vector<std::int64_t>(rows)};
    std::vector<double> decoded[3] = {std::vector<double>(rows), std::vector<double>(rows), std::vector<double>(rows)};
    std::vector<double> ideal[3] = {std::vector<double>(rows), std::vector<double>(rows), std::vector<double>(rows)};
    std::vector<double> angle(rows), lsb(rows), norm(rows), shade8(rows);
    py::list blocks;
    for (std::size_t k = 0; k < rows; ++k) {
        const ref::PixelRow& r = record.rows[k];
        const ref::Vec3 v = ref::decode_normal(r.code, config.arith);
        const double dv[3] = {v.x, v.y, v.z}, iv[3] = {r.ideal.x, r.ideal.y, r.ideal.z};
        t[k] = r.t;
        for (int i = 0; i < 3; ++i) {
            code[i][k] = static_cast<std::int64_t>(ref::to_raw(r.code[i], w));  // W <= 48: fits
            decoded[i][k] = dv[i];
            ideal[i][k] = iv[i];
        }
        angle[k] = r.error.angle_deg;
        lsb[k] = r.error.max_lsb;
        norm[k] = r.error.norm_error;
        overflow[k] = r.result_overflow ? 1 : 0;
        in_line[k] = r.in_line ? 1 : 0;
        blocks.append(py::str(ref::overflow_blocks(r.overflow)));
        shade8[k] = r.shade8;
    }
    // The CSV's columns, in its order (docs/csv-format.md).
    py::dict columns;
    columns["t"] = to_array(t);
    const char* const axes[3] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i) columns[py::str(std::string(axes[i]) + "_code")] = to_array(code[i]);
    for (int i = 0; i < 3; ++i) columns[py::str(axes[i])] = to_array(decoded[i]);
    for (int i = 0; i < 3; ++i) columns[py::str(std::string("ideal_") + axes[i])] = to_array(ideal[i]);
    columns["angle_err_deg"] = to_array(angle);
    columns["max_err_lsb"] = to_array(lsb);
    columns["norm_err"] = to_array(norm);
    columns["overflow"] = to_array(overflow);
    columns["in_line"] = to_array(in_line);
    columns["overflow_blocks"] = blocks;
    columns["err_shade8_lsb"] = to_array(shade8);
    // The header from the CSV writer itself, on the record without its rows; its column line must
    // be these columns (a column the writer gains and this does not is an error, not a gap).
    record.rows.clear();
    std::ostringstream header;
    report::write_line_csv(header, record);
    std::string names;
    for (const auto& [name, column] : columns) names += (names.empty() ? "" : ",") + py::cast<std::string>(name);
    const std::string text = header.str();
    const std::size_t last = text.rfind('\n', text.size() - 2);
    if (text.substr(last + 1) != names + "\n")
        throw std::logic_error("normgen.reference_line: the columns " + names + " are not the CSV writer's " +
                               text.substr(last + 1));
    return py::dict(py::arg("columns") = columns, py::arg("header") = header_keys(text));
}
}  // namespace

void bind_reference(py::module_& m) {
    m.def("_device_config", &device_config, "The checked configuration of `normgen ref`'s device options.");
    m.def("_reference_line", &reference_line, "`normgen ref --csv` as columns and header keys.");
}

}  // namespace normgen::python
