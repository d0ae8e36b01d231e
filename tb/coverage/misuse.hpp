#pragma once
// Covergroup `misuse`: each protocol misuse the driver commits (docs/misuse.md), crossed with
// when it happens in the line (before Start, during the first strobes, mid-line, at the last
// strobe), and how the line ended. Sampled by the handshake checker at the end of each line.
#include "coverage/covergroup.hpp"
#include "sim/line_job.hpp"

namespace normgen::coverage {

Covergroup make_misuse();
void sample_misuse(const tb::LineJob& job, tb::LineEnd end);

}  // namespace normgen::coverage
