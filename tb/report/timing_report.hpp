#pragma once
// The timing part of the `normgen run` report: the delay profile, the timing checks, the
// ready -> load figure and the outcome of the race of open point 10.
#include <ostream>

#include "report/run_outcome.hpp"

namespace normgen::report {

void print_delays(std::ostream& out, const pin::DelayProfile& delays);
void print_timing(std::ostream& out, const TimingFindings& findings);

}  // namespace normgen::report
