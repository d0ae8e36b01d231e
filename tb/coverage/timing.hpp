#pragma once
// Covergroup `timing`: each open point 10 window the timing checker classified (register 46 or
// 49, and what it took: the feedback, the pin data, indistinguishable, neither), whether 35 fell
// by a reset there, and the delay profile of each pin-level run (docs/timing.md).
#include "coverage/covergroup.hpp"
#include <normgen/pin/delay_profile.hpp>

namespace normgen::coverage {

Covergroup make_timing();
// One classified window: register 46 or 49, tb::Op10Outcome (sim/op10_capture.hpp) by its
// number, whether 35 fell by a reset.
void sample_op10(int figure_register, int outcome, bool by_reset);
void sample_delay_profile(const pin::DelayProfile& delays, int width);

}  // namespace normgen::coverage
