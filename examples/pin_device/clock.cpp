#include "clock.hpp"

Clock::Clock(sc_core::sc_module_name name, sc_core::sc_time period) : sc_module(name), half_(period / 2) {
    sc_core::sc_spawn([this] { run(); }, "run");
}

void Clock::run() {
    for (;;) {
        wait(half_);
        pin_32_clock.write(true);
        wait(half_);
        pin_32_clock.write(false);
    }
}
