#pragma once
// The views of the 20 pins (the list: pin_list.hpp). DevicePorts: the ports every model of the
// device has (the pin-level NormalsDevice, the Verilated rtl::VerilatedDevice). DriverPorts: a
// driver's (tb::LineDriver, the TLM transactor): it drives pins 16-23, 27-31 and 33 and watches
// the rest. ObserverPorts: every pin as an input, for the checkers and the strobe monitor.
// PinBundle: the 20 nets a testbench owns, with bind() for the device and every port view.
#include <string>

#include <normgen/pin/pin_list.hpp>

namespace normgen::pin {

// The 20 ports of one view, named after the pins (as in `normgen netlist`). Each a base of its
// user, after sc_module: constructed inside the user's constructor, so the ports are the user's.
template <template <Carries, DrivenBy> class Port>
struct PinPorts {
#define NORMGEN_PORT(name, carries, driven_by, idle) Port<Carries::carries, DrivenBy::driven_by> name{#name};
    NORMGEN_PINS(NORMGEN_PORT)
#undef NORMGEN_PORT
};

using DevicePorts = PinPorts<DevicePort>;
using DriverPorts = PinPorts<DriverPort>;
using ObserverPorts = PinPorts<ObserverPort>;

class PinBundle {
    std::string prefix_;  // first: the nets' names are made from it

public:
#define NORMGEN_NET(name, carries, driven_by, idle) \
    Net<PinValue<Carries::carries>> name{(prefix_ + #name).c_str(), PinValue<Carries::carries>(idle)};
    NORMGEN_PINS(NORMGEN_NET)
#undef NORMGEN_NET

    // Construct inside a module's constructor: the nets are named <module>.<prefix>pin_16_x_n0, ...
    // (a prefix where the module has pin-named ports of its own).
    explicit PinBundle(const std::string& prefix = "");
    PinBundle(const PinBundle&) = delete;
    PinBundle& operator=(const PinBundle&) = delete;

    // Binds every port of `user` named as a pin (its direct children: a device's, a driver's or an
    // observer's 20 ports, or a few of a module's own) to that pin's net. A pin-named port of
    // another type, or named as no pin is (a misspelling), is a wiring error (std::logic_error).
    // Returns the number of ports bound.
    int bind(sc_core::sc_module& user);
};

}  // namespace normgen::pin
