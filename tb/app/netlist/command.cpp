// `normgen netlist`: elaborates the device in the testbench and prints, for every port of every
// leaf module of the device, the full name of the signal it is bound to ("port signal").
#include <iostream>

#include "app/common/device_options.hpp"
#include "app/common/device_request.hpp"
#include "app/netlist/session.hpp"

namespace normgen::cli {

int command_netlist(const Args& args) {
    CommandLine o("normgen netlist", "Prints one 'port signal' pair per line for every leaf module of the device.");
    add_device_options(o);
    if (const auto done = o.parse(args)) return *done;
    tb::netlist_session(tb::parse_device_config(o), std::cout);
    return 0;
}

}  // namespace normgen::cli
