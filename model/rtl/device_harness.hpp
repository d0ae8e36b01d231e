#pragma once
// The pin-level device elaborated on its own, every pin bound to a net of its own name, so that
// its hierarchy can be read (verilog_netlist.hpp) without a testbench.
#include <memory>
#include <vector>

#include "device.hpp"

namespace normgen::rtl {

class DeviceHarness : public sc_core::sc_module {
public:
    DeviceHarness(sc_core::sc_module_name name, const DeviceConfig& config);
    const pin::NormalsDevice& device() const { return device_; }

private:
    pin::NormalsDevice device_;
    std::vector<std::unique_ptr<pin::Bus>> buses_;
    std::vector<std::unique_ptr<pin::Wire>> wires_;
};

}  // namespace normgen::rtl
