// `normgen verilog`: synthesizable Verilog-2005 of the device in one configuration, read from
// the elaborated pin-level model (model/rtl, docs/rtl.md). Written on the thin CLI (CLI11).
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "device_harness.hpp"
#include "input_error.hpp"
#include "output_set.hpp"
#include "thin_cli.hpp"
#include "verilog_netlist.hpp"

namespace normgen::cli {

namespace {
struct VerilogRequest {
    std::string variant = "corrected", out;
    std::optional<int> width, cos_width, counter_width, carry_in;
    std::optional<std::string> rounding, ff_set, ff41_d, mux_select, start_edge, pin27_wiring, counter_load;
};

void add_options(CLI::App& app, VerilogRequest& r) {
    app.add_option("--out", r.out, "directory for the .v files and files.f (created if missing)")->required();
    app.add_option("--variant", r.variant, "preset of every open-point switch: patent or corrected")->capture_default_str();
    app.add_option("--width", r.width, "W, normal registers and adders, bits (default 24)")
        ->check(CLI::Range(ref::min_width, ref::max_width));
    app.add_option("--cos-width", r.cos_width, "C, register 13 (cos phi), bits (default 24)")
        ->check(CLI::Range(ref::min_width, ref::max_width));
    app.add_option("--counter-width", r.counter_width, "K, counter 14, bits (default 16)")
        ->check(CLI::Range(ref::min_counter_width, ref::max_counter_width));
    app.add_option("--rounding", r.rounding, "product cut: truncate or nearest (preset: patent truncate, corrected nearest)");
    app.add_option("--carry-in", r.carry_in, "adder carry-in, OP1 (preset: patent 0, corrected 1)")->check(CLI::Range(0, 1));
    app.add_option("--ff-set", r.ff_set, "S inputs of flip-flops 39/41: grounded or inactive, OP3");
    app.add_option("--ff41-d", r.ff41_d, "D of flip-flop 41 from q or qn of 39, OP4");
    app.add_option("--mux-select", r.mux_select, "what 35 = 0 selects in multiplexers 44/47: text or working, OP5");
    app.add_option("--start-edge", r.start_edge, "edge of pin 31 that sets flip-flop 39: falling or rising, OP6");
    app.add_option("--pin27-wiring", r.pin27_wiring, "registers written by pin 27: description or claim, OP8");
    app.add_option("--counter-load", r.counter_load, "n-2 or n-3, OP9 (the external set-up's, no hardware change)");
}

DeviceConfig config_of(const VerilogRequest& r) {
    DeviceConfig config = DeviceConfig::preset(r.variant);
    if (r.width) config.arith.width = *r.width;
    if (r.cos_width) config.arith.cos_width = *r.cos_width;
    if (r.counter_width) config.counter_width = *r.counter_width;
    if (r.rounding) config.arith.rounding = ref::parse_rounding(*r.rounding);
    if (r.carry_in) config.arith.carry_in = *r.carry_in;
    Variant& v = config.variant;
    if (r.ff_set) v.flip_flop_set = parse_flip_flop_set(*r.ff_set);
    if (r.ff41_d) v.ff41_data = parse_ff41_data(*r.ff41_d);
    if (r.mux_select) v.mux_select = parse_mux_select(*r.mux_select);
    if (r.start_edge) v.start_edge = parse_start_edge(*r.start_edge);
    if (r.pin27_wiring) v.pin27_wiring = parse_pin27_wiring(*r.pin27_wiring);
    if (r.counter_load) v.counter_load = parse_counter_load(*r.counter_load);
    config.validate();
    return config;
}
}  // namespace

int command_verilog(const Args& args) {
    VerilogRequest r;
    CLI::App app{"Writes the device as synthesizable Verilog-2005, one module per block of the elaborated\n"
                 "pin-level model (instance names as in normgen netlist), top module ua18419_device with one\n"
                 "port per pin. files.f lists the files, top last.",
                 "verilog"};
    add_options(app, r);
    if (const auto done = parse_thin(app, args)) return *done;
    const DeviceConfig config = config_of(r);

    std::error_code error;
    std::filesystem::create_directories(r.out, error);
    if (error) throw InputError("--out: cannot create directory '" + r.out + "': " + error.message());
    rtl::DeviceHarness harness("rtl", config);
    sc_core::sc_start(sc_core::SC_ZERO_TIME);  // completes port binding
    const auto files = rtl::device_verilog(harness.device(), rtl::verilog_header(config));

    output::OutputSet outputs;
    for (const rtl::VerilogFile& f : files) outputs.add((std::filesystem::path(r.out) / f.name).string(), "--out").stream() << f.text;
    outputs.commit();
    std::cout << "wrote " << files.size() << " files to " << r.out << " (top module " << rtl::top_module << ")\n";
    check_stdout("the summary");
    return 0;
}

}  // namespace normgen::cli
