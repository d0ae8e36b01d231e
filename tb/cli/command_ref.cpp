// `normgen ref`: the reference arithmetic on one line, no simulation kernel.
#include <iostream>

#include "commands.hpp"
#include "csv_writer.hpp"
#include "device_options.hpp"
#include "input_error.hpp"
#include "output_set.hpp"
#include "text_report.hpp"

namespace normgen::cli {

int command_ref(const Args& args) {
    CommandLine o("normgen ref",
                  "Computes one line with the bit-accurate reference arithmetic (what the datapath computes)\n"
                  "and prints every normal against the ideal slerp; with --lines FILE, every line of FILE.");
    add_device_options(o);
    add_line_options(o);
    o.value("--lines", "FILE", "lines, one row 'ax,ay,az bx,by,bz' each (# comments), of --pixels pixels, instead of --na/--nb");
    o.value("--csv", "FILE", "per-pixel CSV of the (first) line (docs/csv-format.md)");
    o.value("--rows", "R", "rows printed, 0 for none (default 40)");
    if (const auto done = o.parse(args)) return *done;
    if (o.has("--lines") && !lines_from_file(o)) throw InputError("--lines takes a FILE of lines (write ./" + *o.value("--lines") + " for a file of that name)");
    const DeviceConfig config = parse_device_config(o);
    const std::vector<ref::LineSetup> setups = parse_line_setups(o, config);
    const auto rows = static_cast<std::size_t>(o.integer("--rows", 40, 0, 1LL << 40));
    output::OutputSet outputs;
    output::AtomicFile* csv = o.has("--csv") ? &outputs.add(*o.value("--csv"), "--csv") : nullptr;

    std::vector<report::LineRecord> records;
    for (const ref::LineSetup& setup : setups) {
        const long long strobes = config.variant.strobes_per_line(setup.pixels);
        records.push_back(report::make_record("ref", config, setup, ref::reference_line(setup, config.arith, strobes)));
    }
    report::print_setup(std::cout, records.front());
    if (rows > 0) report::print_normals(std::cout, records.front(), rows);
    report::print_accuracy(std::cout, records.front());
    if (lines_from_file(o)) report::print_line_table(std::cout, records);
    if (csv) {
        report::write_line_csv(csv->stream(), records.front());
        outputs.commit();
    }
    return 0;
}

}  // namespace normgen::cli
