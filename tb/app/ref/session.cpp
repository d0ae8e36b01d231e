#include "app/ref/session.hpp"

#include "report/csv_writer.hpp"
#include "app/common/device_request.hpp"
#include <normgen/ref/input_error.hpp>
#include "output/output_set.hpp"
#include <normgen/ref/reference_line.hpp>
#include "report/text_report.hpp"

namespace normgen::tb {

RefRequest ref_request(const RefOptions& o) {
    if (o.lines && !lines_from_file(o.lines))
        throw InputError("--lines takes a FILE of lines (write ./" + *o.lines + " for a file of that name)");
    RefRequest request;
    request.config = device_config(o.device);
    request.lines = line_setups(o.line, o.setup, o.lines, request.config, line_request(o.line, request.config));
    report::RunReportLayout& layout = request.layout;
    layout.rows = static_cast<std::size_t>(cli::rows_option.read(o.report.rows));
    layout.line_table = lines_from_file(o.lines);
    layout.target_shade8 = cli::target_shade8_option.read(o.report.target_shade8);
    layout.target_option = cli::target_shade8_option.name;
    layout.widths_command = cli::widths_command;
    if (o.csv) request.csv = NamedFile{*o.csv, "--csv"};
    return request;
}

void ref_session(const RefRequest& request, std::ostream& out) {
    const DeviceConfig& config = request.config;
    const std::vector<ref::LineSetup>& lines = request.lines;
    const report::RunReportLayout& layout = request.layout;
    const std::optional<NamedFile>& csv_file = request.csv;
    output::OutputSet outputs;
    output::AtomicFile* csv = csv_file ? &outputs.add(csv_file->path, csv_file->name) : nullptr;
    std::vector<ref::LineRecord> records;
    for (const ref::LineSetup& setup : lines) {
        const long long strobes = config.variant.strobes_per_line(setup.pixels);
        records.push_back(ref::make_record("ref", config, setup, ref::reference_line(setup, config.arith, strobes)));
    }
    report::print_setup(out, records.front());
    if (layout.rows > 0) report::print_normals(out, records.front(), layout.rows);
    report::print_accuracy(out, records.front());
    if (layout.line_table) report::print_line_table(out, records);
    report::print_verdict(out, records, layout.target_shade8, layout.target_option, layout.widths_command);
    if (!csv) return;
    report::write_line_csv(csv->stream(), records.front());
    outputs.commit();
}

}  // namespace normgen::tb
