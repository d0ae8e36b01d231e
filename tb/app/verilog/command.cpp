// `normgen verilog`: synthesizable Verilog-2005 of the device in one configuration, read from
// the elaborated pin-level model (model/rtl, docs/rtl.md). Its device options are run's.
#include "app/common/device_options.hpp"
#include "app/common/device_request.hpp"
#include <normgen/ref/input_error.hpp>
#include "output/standard_output.hpp"
#include "app/verilog/session.hpp"

namespace normgen::cli {

int command_verilog(const Args& args) {
    CommandLine o("normgen verilog",
                  "Writes the device as synthesizable Verilog-2005, one module per block of the elaborated\n"
                  "pin-level model (instance names as in normgen netlist), top module ua18419_device with one\n"
                  "port per pin. files.f lists the files, top last.");
    o.value("--out", "DIR", "directory for the .v files and files.f (created if missing); required");
    o.flag("--quiet", "no summary on standard output, no 'wrote FILE' lines; errors and the exit code stay");
    add_device_options(o);
    if (const auto done = o.parse(args)) return *done;
    if (!o.has("--out")) throw InputError("--out is required: the directory for the .v files");
    const std::string dir = *o.value("--out");
    const DeviceConfig config = tb::parse_device_config(o);
    tb::verilog_session(config, dir, output::report_stream(o.flag("--quiet")));
    output::finish_standard_output("the summary");
    return 0;
}

}  // namespace normgen::cli
