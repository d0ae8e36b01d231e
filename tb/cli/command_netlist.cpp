// `normgen netlist`: elaborates the device in the testbench and prints, for every port of every
// leaf module of the device, the full name of the signal it is bound to ("port signal").
#include <iostream>

#include "commands.hpp"
#include "device_options.hpp"
#include "netlist_dump.hpp"
#include "testbench.hpp"

namespace normgen::cli {

int command_netlist(const Args& args) {
    CommandLine o("normgen netlist", "Prints one 'port signal' pair per line for every leaf module of the device.");
    add_device_options(o);
    if (const auto done = o.parse(args)) return *done;
    tb::TestbenchOptions options;
    options.config = parse_device_config(o);
    tb::Testbench bench("tb", options);
    sc_core::sc_start(sc_core::SC_ZERO_TIME);  // completes port binding
    for (const auto& [port, signal] : tb::netlist_of(bench.device())) std::cout << port << ' ' << signal << '\n';
    return 0;
}

}  // namespace normgen::cli
