#pragma once
// The device of Fig. 1: ports are pins 16-35, nets 36 and 37 are signals. Three slices,
// register 13, counter 14 and control unit 15.
#include <memory>

#include <normgen/pin/control_unit.hpp>
#include <normgen/pin/data_register.hpp>
#include <normgen/pin/down_counter.hpp>
#include <normgen/pin/pin_bundle.hpp>
#include <normgen/pin/slice.hpp>

namespace normgen::pin {

// The ports are pins 16-35 (DevicePorts).
class NormalsDevice : public sc_core::sc_module, public DevicePorts {
public:
    NormalsDevice(sc_core::sc_module_name name, const DeviceConfig& config, const DelayProfile& delays = {});

    const DeviceConfig& config() const { return config_; }
    const Slice& slice(int axis) const { return *slices_[axis]; }
    const DataRegister& register_13() const { return register_13_; }
    const Bus& register_13_output() const { return net_register_13_out_; }
    const DownCounter& counter_14() const { return counter_14_; }
    const ControlUnit& control_unit_15() const { return control_unit_15_; }
    const Wire& net_36() const { return net_36_; }
    const Wire& net_37() const { return net_37_; }

private:
    void wire_pin_27_and_28();

    DeviceConfig config_;
    std::unique_ptr<Slice> slices_[3];
    DataRegister register_13_;
    DownCounter counter_14_;
    ControlUnit control_unit_15_;
    Wire net_36_, net_37_;
    Bus net_register_13_out_;
    // Open point 8, claim wiring only: pin 27 shorted to pin 28 at register 4's control 1
    // (modelled as a wired AND) and register 7's control 1 left open (a TTL input floats high).
    std::unique_ptr<AndGate> short_27_28_;
    std::unique_ptr<Wire> net_short_27_28_, floating_input_;
};

}  // namespace normgen::pin
