#pragma once
// The 20 pins of Fig. 1 declared once. DevicePorts: the ports every model of the device has (the
// pin-level NormalsDevice, the Verilated rtl::VerilatedDevice). DriverPorts: the 14 inputs of
// the device a driver writes (tb::LineDriver, the TLM transactor). PinBundle: the 20 nets a
// testbench owns, with bind() for the device and for every driver, monitor and checker.
#include <string>

#include "types.hpp"

namespace normgen::pin {

// A base of each device class, after sc_module: constructed inside the device's constructor, so
// the ports are the device's, named as in `normgen netlist`.
struct DevicePorts {
    BusIn pin_16_x_n0, pin_17_x_n1, pin_18_y_n0, pin_19_y_n1, pin_20_z_n0, pin_21_z_n1;
    BusIn pin_22_cos, pin_23_count;
    BusOut pin_24_x, pin_25_y, pin_26_z;
    WireIn pin_27_write_n0, pin_28_write_n1, pin_29_write_cos, pin_30_load_n;
    WireIn pin_31_start_n, pin_32_clock, pin_33_reset_n;
    WireOut pin_34_valid, pin_35_busy;

    DevicePorts();
};

// A base of each driver class, after sc_module: pins 16-23, 27-31 and 33 as outputs.
struct DriverPorts {
    BusOut pin_16_x_n0, pin_17_x_n1, pin_18_y_n0, pin_19_y_n1, pin_20_z_n0, pin_21_z_n1;
    BusOut pin_22_cos, pin_23_count;
    WireOut pin_27_write_n0, pin_28_write_n1, pin_29_write_cos, pin_30_load_n;
    WireOut pin_31_start_n, pin_33_reset_n;

    DriverPorts();
};

// The pins as signals, for tracing and for checkers that watch them.
struct DevicePins {
    const Bus *n0[3], *n1[3], *cos, *count, *out[3];
    const Wire *write_n0, *write_n1, *write_cos, *load_n, *start_n, *clock, *reset_n, *valid, *busy;
};

class PinBundle {
public:
    Bus pin_16_x_n0, pin_17_x_n1, pin_18_y_n0, pin_19_y_n1, pin_20_z_n0, pin_21_z_n1;
    Bus pin_22_cos, pin_23_count;
    Bus pin_24_x, pin_25_y, pin_26_z;
    Wire pin_27_write_n0, pin_28_write_n1, pin_29_write_cos, pin_30_load_n;  // active low: idle high
    Wire pin_31_start_n, pin_32_clock, pin_33_reset_n;
    Wire pin_34_valid, pin_35_busy;

    // Construct inside a module's constructor: the nets are named <module>.<prefix>pin_16_x_n0, ...
    // (a prefix where the module has pin-named ports of its own).
    explicit PinBundle(const std::string& prefix = "");
    PinBundle(const PinBundle&) = delete;
    PinBundle& operator=(const PinBundle&) = delete;

    // Binds every port of `user` named as a pin (its direct children: a device's 20 ports, a
    // driver's or a checker's few) to that pin's net. A pin-named port of another type is a wiring
    // error. Returns the number of ports bound.
    int bind(sc_core::sc_module& user);

    DevicePins signals() const;

private:
    std::string prefix_;
};

}  // namespace normgen::pin
