// `normgen ref`: the reference arithmetic on one line, no simulation kernel.
#include "app/common/device_options.hpp"
#include "app/ref/session.hpp"
#include "output/standard_output.hpp"

namespace normgen::cli {

int command_ref(const Args& args) {
    CommandLine o("normgen ref",
                  "Computes one line with the bit-accurate reference arithmetic (what the datapath computes)\n"
                  "and prints every normal against the ideal slerp; with --lines FILE, every line of FILE.");
    add_device_options(o);
    add_line_options(o);
    add_setup_options(o);
    o.value("--lines", "FILE",
            "lines, one row 'ax,ay,az bx,by,bz' each (# comments), of --pixels pixels, instead of --na/--nb");
    o.value("--csv", "FILE", "per-pixel CSV of the (first) line (docs/csv-format.md)");
    add_report_options(o);
    if (const auto done = o.parse(args)) return *done;
    const tb::RefRequest request = tb::ref_request(o);
    tb::ref_session(request, output::report_stream(o.flag("--quiet")));
    return 0;
}

}  // namespace normgen::cli
