#include "app/ref/session.hpp"

#include "report/csv_writer.hpp"
#include "app/common/device_request.hpp"
#include <normgen/ref/input_error.hpp>
#include "output/output_set.hpp"
#include <normgen/ref/reference_line.hpp>
#include "report/text_report.hpp"

namespace normgen::tb {

RefRequest ref_request(const OptionValues& o) {
    if (o.has("--lines") && !lines_from_file(o))
        throw InputError("--lines takes a FILE of lines (write ./" + *o.value("--lines") + " for a file of that name)");
    RefRequest request;
    request.config = parse_device_config(o);
    request.lines = parse_line_setups(o, request.config, parse_line(o, request.config));
    report::RunReportLayout& layout = request.layout;
    layout.rows = static_cast<std::size_t>(o.integer("--rows", 40, 0, 1LL << 40));
    layout.line_table = lines_from_file(o);
    layout.target_shade8 = o.real("--target-shade8", 0.5, 0, 255, OptionValues::Lower::open);
    if (o.has("--csv")) request.csv = NamedFile{*o.value("--csv"), "--csv"};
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
    report::print_verdict(out, records, layout.target_shade8);
    if (!csv) return;
    report::write_line_csv(csv->stream(), records.front());
    outputs.commit();
}

}  // namespace normgen::tb
