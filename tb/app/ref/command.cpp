// `normgen ref`: the reference arithmetic on one line, no simulation kernel.
#include "app/common/device_options.hpp"
#include "app/ref/session.hpp"
#include "output/standard_output.hpp"

namespace normgen::cli {

namespace {
const TextOption csv_option{"--csv", "FILE", "per-pixel CSV of the (first) line (docs/csv-format.md)"};
}  // namespace

int command_ref(const Args& args) {
    Command c("normgen ref",
              "Computes one line with the bit-accurate reference arithmetic (what the datapath computes)\n"
              "and prints every normal against the ideal slerp; with --lines FILE, every line of FILE.");
    tb::RefOptions o;
    add_device_options(c, o.device);
    add_line_options(c, o.line);
    add_setup_options(c, o.setup);
    c.add(lines_file_option, o.lines);
    c.add(csv_option, o.csv);
    add_report_options(c, o.report);
    return c.run(args, [&] {
        tb::ref_session(tb::ref_request(o), output::report_stream(o.report.quiet));
        return 0;
    });
}

}  // namespace normgen::cli
