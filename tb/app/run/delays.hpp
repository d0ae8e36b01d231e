#pragma once
// The timing part of a run request from text, as `normgen run` and a script give it: delays,
// timing-check limits, and the clock the device's clocked paths allow (docs/timing.md). Errors
// are FieldErrors naming delays, delay, timing_limits.
#include <systemc>

#include <optional>
#include <string>

#include <normgen/pin/delay_profile.hpp>
#include "sim/timing_checker.hpp"

namespace normgen::tb {

// "10ns", "2.5 ns", "500ps", "1us", or a bare number of ns; >= 0. The FieldError names `field`
// (and `what`, the key it is for: "delay gate takes times like ...").
sc_core::sc_time parse_time(const std::string& text, const std::string& field, const std::string& what = "");

// `profile` zero|typical at width W, then `overrides` "TYPE=TIME[,...]" if given.
pin::DelayProfile delays_from_text(const std::string& profile, const std::optional<std::string>& overrides, int width);
// The default limits for `delays`, then `overrides` "setup|hold|pulse=TIME[,...]" if given.
TimingLimits limits_from_text(const pin::DelayProfile& delays, const std::optional<std::string>& overrides);

// The shortest clock period in whole ns at which every clocked path meets its set-up time.
double minimum_clock_ns(const pin::DelayProfile& delays, const TimingLimits& limits);

}  // namespace normgen::tb
