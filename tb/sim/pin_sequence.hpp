#pragma once
// The Fig. 5 pin steps every driver of the device performs the same way: LineDriver (one line
// after another from its own thread) and the TLM transactor (tb/tlm, inside b_transport).
// Both functions wait, so they run in an SC_THREAD or in a b_transport called from one.
#include <normgen/ref/line_setup.hpp>
#include <normgen/pin/pin_bundle.hpp>

namespace normgen::tb {

struct DriverTiming {
    sc_core::sc_time setup = sc_core::sc_time(10, sc_core::SC_NS);  // data stable before a write edge
    sc_core::sc_time pulse = sc_core::sc_time(10, sc_core::SC_NS);  // width of every low pulse
    sc_core::sc_time hold = sc_core::sc_time(10, sc_core::SC_NS);   // data held after a write edge
    long long timeout_margin_cycles = 8;                          // beyond the expected strobes
};

// The default 10 ns set-up / pulse / hold is a cycle-view convenience: through a 15 ns
// multiplexer and a 10 ns AND it leaves register 46 less than the 74LS174's 20 ns set-up, and a
// 10 ns Start pulse is below the 74LS74's 25 ns clock pulse width. With delays: 50 ns each.
inline DriverTiming driver_timing_for_74ls() {
    DriverTiming t;
    t.setup = t.pulse = t.hold = sc_core::sc_time(50, sc_core::SC_NS);
    return t;
}

// `pin` low for timing.pulse (the rising edge writes), then high for timing.hold.
void low_pulse(pin::WireOut& pin, const DriverTiming& timing);

// Data of `line` on 16-23, without waiting.
void put_line_data(pin::DriverPorts& pins, const ref::LineSetup& line);

// Data of `line` on 16-23, set-up time, then the low pulses on 27, 28, 29 and 30.
void load_line(pin::DriverPorts& pins, const ref::LineSetup& line, const DriverTiming& timing);

}  // namespace normgen::tb
