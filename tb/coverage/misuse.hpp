#pragma once
// Covergroup `misuse`: each protocol misuse the driver commits (docs/misuse.md), crossed with
// when it happens in the line (before Start, during the first strobes, mid-line, at the last
// strobe), and how the line ended. Sampled by the handshake checker at the end of each line.
#include "coverage/covergroup.hpp"

namespace normgen::coverage {

// One misused line as the checker saw it, in plain values (tb::Misuse and tb::LineEnd of
// sim/line_job.hpp by their numbers), so that the coverage model stands below the testbench.
struct MisuseSeen {
    int kind = 0;                   // tb::Misuse; 0 (none) a clean line, not sampled
    bool mid_line = false;          // tb::is_mid_line(kind): committed while the line runs
    long long after_strobes = 0;    // when, for a mid-line kind
    long long expected_strobes = 0;
    int line_end = 0;               // tb::LineEnd
};

Covergroup make_misuse();
void sample_misuse(const MisuseSeen& seen);

}  // namespace normgen::coverage
