#pragma once
// The pin-level device elaborated on its own, its 20 pins bound to a pin bundle, so that its
// hierarchy can be read (verilog_netlist.hpp) without a testbench.
#include <normgen/pin/device.hpp>

namespace normgen::rtl {

class DeviceHarness : public sc_core::sc_module {
public:
    DeviceHarness(sc_core::sc_module_name name, const DeviceConfig& config);
    const pin::NormalsDevice& device() const { return device_; }

private:
    pin::PinBundle pins_;
    pin::NormalsDevice device_;
};

}  // namespace normgen::rtl
