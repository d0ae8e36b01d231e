// `normgen ref`: the reference arithmetic on one line, no simulation kernel.
#include <iostream>

#include "commands.hpp"
#include "csv_writer.hpp"
#include "device_options.hpp"
#include "output_set.hpp"
#include "text_report.hpp"

namespace normgen::cli {

namespace {
const char* const help =
    "usage: normgen ref [options]\n"
    "Computes one line with the bit-accurate reference arithmetic (what the datapath computes)\n"
    "and prints every normal against the ideal slerp.\n";
}

int command_ref(const Args& args) {
    const Options o(args, merge({device_value_options, line_value_options, {"--csv", "--rows"}}), {"--help"});
    if (o.flag("--help")) {
        std::cout << help << device_options_help << line_options_help
                  << "  --csv FILE                   per-pixel CSV (docs/csv-format.md)\n"
                     "  --rows R                     rows printed, 0 for none (default 40)\n";
        return 0;
    }
    const DeviceConfig config = parse_device_config(o);
    const LineRequest line = parse_line(o, config);
    const auto rows = static_cast<std::size_t>(o.integer("--rows", 40, 0, 1LL << 40));
    output::OutputSet outputs;
    output::AtomicFile* csv = o.has("--csv") ? &outputs.add(*o.value("--csv"), "--csv") : nullptr;

    const ref::LineSetup setup = ref::setup_line(line.na, line.nb, line.pixels, config);
    const long long strobes = config.variant.strobes_per_line(line.pixels);
    const auto record = report::make_record("ref", config, setup, ref::reference_line(setup, config.arith, strobes));
    report::print_setup(std::cout, record);
    if (rows > 0) report::print_normals(std::cout, record, rows);
    report::print_accuracy(std::cout, record);
    if (csv) {
        report::write_line_csv(csv->stream(), record);
        outputs.commit();
    }
    return 0;
}

}  // namespace normgen::cli
