// `normgen verilog`: synthesizable Verilog-2005 of the device in one configuration, read from
// the elaborated pin-level model (model/rtl, docs/rtl.md). Its device options are run's.
#include <filesystem>
#include <iostream>

#include "device_harness.hpp"
#include "device_options.hpp"
#include "input_error.hpp"
#include "output_set.hpp"
#include "thin_cli.hpp"
#include "verilog_netlist.hpp"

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
    const DeviceConfig config = parse_device_config(o);
    std::ostream& out = report_out(o.flag("--quiet"));

    std::error_code error;
    std::filesystem::create_directories(dir, error);
    if (error) throw InputError("--out: cannot create directory '" + dir + "': " + error.message());
    rtl::DeviceHarness harness("rtl", config);
    sc_core::sc_start(sc_core::SC_ZERO_TIME);  // completes port binding
    const auto files = rtl::device_verilog(harness.device(), rtl::verilog_header(config));

    output::OutputSet outputs;
    for (const rtl::VerilogFile& f : files) outputs.add((std::filesystem::path(dir) / f.name).string(), "--out").stream() << f.text;
    outputs.commit();
    out << "wrote " << files.size() << " files to " << dir << " (top module " << rtl::top_module << ")\n";
    check_stdout("the summary");
    return 0;
}

}  // namespace normgen::cli
