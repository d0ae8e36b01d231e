#include "app/netlist/session.hpp"

#include "sim/netlist_dump.hpp"
#include "sim/testbench.hpp"

namespace normgen::tb {

void netlist_session(const DeviceConfig& config, std::ostream& out) {
    TestbenchOptions options;
    options.config = config;
    Testbench bench("tb", options);
    sc_core::sc_start(sc_core::SC_ZERO_TIME);  // completes port binding
    for (const auto& [port, signal] : netlist_of(bench.device())) out << port << ' ' << signal << '\n';
}

}  // namespace normgen::tb
