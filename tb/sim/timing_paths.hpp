#pragma once
// The device's clocked paths, timed from the delay profile (a static check beside the event
// checks of TimingChecker): a path longer than a clock period delivers its data after the next
// edge, outside every set-up window, so only its delay against its budget shows it.
#include <string>
#include <vector>

#include <normgen/pin/delay_profile.hpp>

namespace normgen::tb {

struct TimingPath {
    std::string name;        // what launches it -> what must capture it
    std::string blocks;      // the blocks along it
    double delay_ns = 0;     // launch to arrival, plus the capturing edge's set-up
    double budget_ns = 0;    // time from the launching clock edge to the capturing edge
    double slack_ns() const { return budget_ns - delay_ns; }
    double min_period_ns = 0;  // the clock period at which the slack is zero
};

// "name: delay D ns against budget B ns (slack S ns; blocks); minimum clock period P ns"
std::string describe(const TimingPath& path);

// Paths for clock period `period` and capture set-up `setup` (50 % duty clock on pin 32).
std::vector<TimingPath> clocked_paths(const pin::DelayProfile& delays, sc_core::sc_time period, sc_core::sc_time setup);

}  // namespace normgen::tb
