#pragma once
// Pin 32: a free-running clock of the given period, first edge rising.
#include <systemc>

struct Clock : sc_core::sc_module {
    sc_core::sc_out<bool> pin_32_clock{"pin_32_clock"};  // named as the pin: PinBundle::bind finds it

    Clock(sc_core::sc_module_name name, sc_core::sc_time period);

private:
    void run();
    sc_core::sc_time half_;
};
