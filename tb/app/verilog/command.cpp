// `normgen verilog`: synthesizable Verilog-2005 of the device in one configuration, read from
// the elaborated pin-level model (model/rtl, docs/rtl.md). Its device options are run's.
#include "app/common/device_request.hpp"
#include "app/verilog/session.hpp"
#include "output/standard_output.hpp"

namespace normgen::cli {

namespace {
const TextOption out_option{"--out", "DIR", "directory for the .v files and files.f (created if missing)"};
const FlagOption summary_quiet_option{
    "--quiet", "no summary on standard output, no 'wrote FILE' lines; errors and the exit code stay"};
}  // namespace

int command_verilog(const Args& args) {
    Command c("normgen verilog",
              "Writes the device as synthesizable Verilog-2005, one module per block of the elaborated\n"
              "pin-level model (instance names as in normgen netlist), top module ua18419_device with one\n"
              "port per pin. files.f lists the files, top last.");
    std::optional<std::string> dir;
    bool quiet = false;
    c.add(out_option, dir)->required();
    c.add(summary_quiet_option, quiet);
    tb::DeviceOptions o;
    add_device_options(c, o);
    return c.run(args, [&] {
        tb::verilog_session(tb::device_config(o), *dir, output::report_stream(quiet));
        output::finish_standard_output("the summary");
        return 0;
    });
}

}  // namespace normgen::cli
