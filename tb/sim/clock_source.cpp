#include "sim/clock_source.hpp"

#include <normgen/pin/process.hpp>

namespace normgen::tb {

ClockSource::ClockSource(sc_core::sc_module_name name, sc_core::sc_time period)
    : sc_module(name), clock("clock"), period_(period), half_(period / 2) {
    // Runs at time 0: drives the clock low, then toggles every half period.
    pin::spawn_method(*this, &ClockSource::toggle, "toggle", {tick_});
}

void ClockSource::start() {
    if (running_) return;
    running_ = true;
    restart_.notify(sc_core::SC_ZERO_TIME);
}

void ClockSource::toggle() {
    if (!running_) {
        next_trigger(restart_);
        return;
    }
    clock.write(level_);
    if (level_) ++rising_edges_;
    level_ = !level_;
    tick_.notify(half_);
}

}  // namespace normgen::tb
