#pragma once
// The limits of the timing checks (docs/timing.md): set-up / hold windows around write edges
// and the narrowest pulse on 34-37 that is not a glitch.
#include <systemc>

namespace normgen::tb {

struct TimingLimits {
    // Data must not change within `setup` before an edge nor `hold` after it. A change at the
    // same instant as the edge and not in a later delta cycle is always a race (zero-margin set-up).
    sc_core::sc_time setup = sc_core::SC_ZERO_TIME;
    sc_core::sc_time hold = sc_core::SC_ZERO_TIME;
    // Pulses on 34-37 narrower than this are glitches; zero-width (delta) pulses always are.
    sc_core::sc_time min_pulse = sc_core::SC_ZERO_TIME;

    // The cycle view checks only same-instant races; with delays, the 74LS174 / 74LS74 figures.
    static TimingLimits for_zero_delay() { return {}; }
    static TimingLimits for_ttl() {
        using sc_core::SC_NS;
        // 74LS174: set-up 20 ns, hold 5 ns, clock pulse width 20 ns (74LS193 count pulse 20 ns).
        return {sc_core::sc_time(20, SC_NS), sc_core::sc_time(5, SC_NS), sc_core::sc_time(20, SC_NS)};
    }
};

}  // namespace normgen::tb
