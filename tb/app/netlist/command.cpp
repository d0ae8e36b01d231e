// `normgen netlist`: elaborates the device in the testbench and prints, for every port of every
// leaf module of the device, the full name of the signal it is bound to ("port signal").
#include <iostream>

#include "app/common/device_request.hpp"
#include "app/netlist/session.hpp"

namespace normgen::cli {

int command_netlist(const Args& args) {
    Command c("normgen netlist", "Prints one 'port signal' pair per line for every leaf module of the device.");
    tb::DeviceOptions o;
    add_device_options(c, o);
    return c.run(args, [&] {
        tb::netlist_session(tb::device_config(o), std::cout);
        return 0;
    });
}

}  // namespace normgen::cli
