#pragma once
// The 20 pins of Fig. 1 (docs/device.md, "Pins"), listed once. Every view of them is made from
// this list, in its order: the device's ports (DevicePorts), a driver's (DriverPorts), a
// checker's or monitor's (ObserverPorts), the testbench's nets (PinBundle), PinBundle::bind's
// lookup by name and the VCD's pin traces.
//
// NORMGEN_PINS(X) calls X(name, carries, driven_by, idle) for each pin:
//   carries    normal (a W-bit register code), cos (C bits), count (K bits) or wire (one bit)
//   driven_by  driver (the external unit's Fig. 5 sequence), clock (the clock source) or device
//   idle       the level its net starts at: 1 for the active-low controls, which rest high
#include <type_traits>

#include <normgen/pin/types.hpp>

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

// NORMGEN_IF_INPUT(driven_by, ...) keeps its text for a pin the device reads (driven by the
// driver or the clock) and drops it for one the device drives; NORMGEN_IF_OUTPUT the reverse.
#define NORMGEN_IF_INPUT(driven_by, ...) NORMGEN_IF_INPUT_##driven_by(__VA_ARGS__)
#define NORMGEN_IF_INPUT_driver(...) __VA_ARGS__
#define NORMGEN_IF_INPUT_clock(...) __VA_ARGS__
#define NORMGEN_IF_INPUT_device(...)
#define NORMGEN_IF_OUTPUT(driven_by, ...) NORMGEN_IF_OUTPUT_##driven_by(__VA_ARGS__)
#define NORMGEN_IF_OUTPUT_driver(...)
#define NORMGEN_IF_OUTPUT_clock(...)
#define NORMGEN_IF_OUTPUT_device(...) __VA_ARGS__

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

// The list as data, for code that writes about the pins rather than binding them (the rtl glue).
struct PinInfo {
    const char* name;
    Carries carries;
    DrivenBy driven_by;
};
inline constexpr PinInfo pin_table[] = {
#define NORMGEN_PIN_INFO(name, carries, driven_by, idle) {#name, Carries::carries, DrivenBy::driven_by},
    NORMGEN_PINS(NORMGEN_PIN_INFO)
#undef NORMGEN_PIN_INFO
};
// How many pins the device drives (24-26, 34, 35): the rest it reads.
constexpr int device_driven_pins() {
    int n = 0;
    for (const PinInfo& p : pin_table) n += p.driven_by == DrivenBy::device ? 1 : 0;
    return n;
}

}  // namespace normgen::pin
