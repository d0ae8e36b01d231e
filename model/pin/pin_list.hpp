#pragma once
// The 20 pins of Fig. 1 (SPEC.md, "Device pins"), listed once. Every view of them is made from
// this list, in its order: the device's ports (DevicePorts), a driver's (DriverPorts), a
// checker's or monitor's (ObserverPorts), the testbench's nets (PinBundle), PinBundle::bind's
// lookup by name and the VCD's pin traces.
//
// NORMGEN_PINS(X) calls X(name, carries, driven_by, idle) for each pin:
//   carries    normal (a W-bit register code), cos (C bits), count (K bits) or wire (one bit)
//   driven_by  driver (the external unit's Fig. 5 sequence), clock (the clock source) or device
//   idle       the level its net starts at: 1 for the active-low controls, which rest high
#include <type_traits>

#include "types.hpp"

// clang-format off
#define NORMGEN_PINS(X)                               \
    X(pin_16_x_n0,      normal, driver, 0)            \
    X(pin_17_x_n1,      normal, driver, 0)            \
    X(pin_18_y_n0,      normal, driver, 0)            \
    X(pin_19_y_n1,      normal, driver, 0)            \
    X(pin_20_z_n0,      normal, driver, 0)            \
    X(pin_21_z_n1,      normal, driver, 0)            \
    X(pin_22_cos,       cos,    driver, 0)            \
    X(pin_23_count,     count,  driver, 0)            \
    X(pin_24_x,         normal, device, 0)            \
    X(pin_25_y,         normal, device, 0)            \
    X(pin_26_z,         normal, device, 0)            \
    X(pin_27_write_n0,  wire,   driver, 1)            \
    X(pin_28_write_n1,  wire,   driver, 1)            \
    X(pin_29_write_cos, wire,   driver, 1)            \
    X(pin_30_load_n,    wire,   driver, 1)            \
    X(pin_31_start_n,   wire,   driver, 1)            \
    X(pin_32_clock,     wire,   clock,  0)            \
    X(pin_33_reset_n,   wire,   driver, 1)            \
    X(pin_34_valid,     wire,   device, 0)            \
    X(pin_35_busy,      wire,   device, 0)
// clang-format on

namespace normgen::pin {

enum class Carries { normal, cos, count, wire };
enum class DrivenBy { driver, clock, device };

template <Carries C>
using PinValue = std::conditional_t<C == Carries::wire, bool, bus_t>;

// A pin's port in each view: an output where the view drives the pin, else an input.
template <Carries C, DrivenBy D>
using DevicePort = std::conditional_t<D == DrivenBy::device, sc_core::sc_out<PinValue<C>>, sc_core::sc_in<PinValue<C>>>;
template <Carries C, DrivenBy D>
using DriverPort = std::conditional_t<D == DrivenBy::driver, sc_core::sc_out<PinValue<C>>, sc_core::sc_in<PinValue<C>>>;
template <Carries C, DrivenBy>
using ObserverPort = sc_core::sc_in<PinValue<C>>;

}  // namespace normgen::pin
