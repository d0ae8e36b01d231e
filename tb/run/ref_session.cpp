#include "ref_session.hpp"

#include "csv_writer.hpp"
#include "output_set.hpp"
#include "reference_line.hpp"
#include "text_report.hpp"

namespace normgen::tb {

void ref_session(const DeviceConfig& config, const std::vector<ref::LineSetup>& lines,
                 const report::RunReportLayout& layout, const std::optional<NamedFile>& csv_file, std::ostream& out) {
    output::OutputSet outputs;
    output::AtomicFile* csv = csv_file ? &outputs.add(csv_file->path, csv_file->name) : nullptr;
    std::vector<report::LineRecord> records;
    for (const ref::LineSetup& setup : lines) {
        const long long strobes = config.variant.strobes_per_line(setup.pixels);
        records.push_back(report::make_record("ref", config, setup, ref::reference_line(setup, config.arith, strobes)));
    }
    report::print_setup(out, records.front());
    if (layout.rows > 0) report::print_normals(out, records.front(), layout.rows);
    report::print_accuracy(out, records.front());
    if (layout.line_table) report::print_line_table(out, records);
    if (!csv) return;
    report::write_line_csv(csv->stream(), records.front());
    outputs.commit();
}

}  // namespace normgen::tb
