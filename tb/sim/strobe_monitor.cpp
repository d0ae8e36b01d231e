#include "sim/strobe_monitor.hpp"

#include <normgen/pin/process.hpp>

namespace normgen::tb {

StrobeMonitor::StrobeMonitor(sc_core::sc_module_name name) : sc_module(name) {
    pin::spawn_method(*this, &StrobeMonitor::sample, "sample", {pin_34_valid.pos()}, pin::FirstRun::on_trigger);
}

void StrobeMonitor::sample() {
    ++strobes_;
    const Strobe s{sc_core::sc_time_stamp(), {pin_24_x.read(), pin_25_y.read(), pin_26_z.read()}};
    for (StrobeListener* l : listeners_) l->on_strobe(s);
}

}  // namespace normgen::tb
