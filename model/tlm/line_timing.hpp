#pragma once
// The timing model of one line, as the pin-level model behaves (measured in tb/tests/tlm,
// docs/tlm.md "Timing model"). All times are absolute simulation times on the clock of pin 32
// as tb::ClockSource drives it: low at t = 0, then toggling every half period H, so falling
// edges at 2kH (k >= 1) and rising edges at (2k+1)H.
#include <systemc>

#include <cstdint>

#include <normgen/ref/variant.hpp>

namespace normgen::tlm_model {

// How the bus wrapper sequences the pins (the conventions of tb::DriverTiming, same defaults).
struct SequenceTiming {
    sc_core::sc_time setup = sc_core::sc_time(10, sc_core::SC_NS);  // data on 16-23 before the first write edge
    sc_core::sc_time pulse = sc_core::sc_time(10, sc_core::SC_NS);  // width of every low pulse (27-31, 33)
    sc_core::sc_time hold = sc_core::sc_time(10, sc_core::SC_NS);   // after every pulse
};

// START: data on 16-23, setup, low pulses on 27, 28, 29, 30 and 31, each followed by hold.
sc_core::sc_time start_command_duration(const SequenceTiming& timing);
// RESET: a low pulse on 33 and hold.
sc_core::sc_time reset_command_duration(const SequenceTiming& timing);

class ClockTimeline {
public:
    explicit ClockTimeline(sc_core::sc_time period);
    sc_core::sc_time half() const { return half_; }  // period / 2 rounded as SystemC rounds it
    sc_core::sc_time cycle() const { return half_ + half_; }
    // The first falling edge at or after t: flip-flop 41 clocks on it (inverter 40).
    sc_core::sc_time falling_edge_at_or_after(sc_core::sc_time t) const;

private:
    sc_core::sc_time half_;
};

struct LineTimes {
    sc_core::sc_time start_edge;    // the edge of 31 that sets flip-flop 39
    sc_core::sc_time busy_rise;     // flip-flop 41 sets: 35 rises
    sc_core::sc_time first_strobe;  // 34 rises on the next rising clock edge (AND 42)
    sc_core::sc_time strobe_period;
    long long strobes = 0;          // counter value + 1 (the borrow during the last strobe)
    sc_core::sc_time busy_fall;     // the falling edge after the last strobe: 35 falls

    sc_core::sc_time strobe(long long k) const;  // 34's k-th rising edge, k = 0 .. strobes-1
};

// Strobes on 34 for the value loaded into counter 14 (masked to its width, as the 74193s are).
long long strobes_for_count(std::uint64_t count, int counter_width);

// The line whose START command begins at `start_request` (the pins start moving then).
LineTimes line_times(sc_core::sc_time start_request, const SequenceTiming& timing, StartEdge edge,
                     const ClockTimeline& clock, long long strobes);

}  // namespace normgen::tlm_model
