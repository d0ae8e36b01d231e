#pragma once
// The reference clock on pin 32: low first, then a 50 % duty square wave; can be stopped
// (clock-stopped misuse) and restarted.
#include <normgen/pin/types.hpp>

namespace normgen::tb {

class ClockSource : public sc_core::sc_module {
public:
    pin::WireOut clock;

    ClockSource(sc_core::sc_module_name name, sc_core::sc_time period);
    sc_core::sc_time period() const { return period_; }
    void stop() { running_ = false; }
    void start();
    unsigned long long rising_edges() const { return rising_edges_; }

private:
    void toggle();
    sc_core::sc_time period_, half_;
    bool running_ = true, level_ = false;
    unsigned long long rising_edges_ = 0;
    sc_core::sc_event restart_;
    sc_core::sc_event tick_;  // the next half period (static sensitivity: cheaper than next_trigger(time))
};

}  // namespace normgen::tb
