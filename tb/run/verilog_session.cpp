#include "verilog_session.hpp"

#include <systemc>

#include <filesystem>

#include "device_harness.hpp"
#include "input_error.hpp"
#include "output_set.hpp"
#include "verilog_netlist.hpp"

namespace normgen::tb {

void verilog_session(const DeviceConfig& config, const std::string& dir, std::ostream& out) {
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
}

}  // namespace normgen::tb
