#pragma once
// Covergroup `handshake`: the transitions of (34, 35), what 35's fall follows, how each line
// starts (first, back to back, after a reset) and Start against busy (docs/coverage.md). Illegal
// bins: 34 rising while 35 is low, 34 rising with 35 in one instant, 35 rising while 34 is high.
// Sampled by the handshake checker, which sees every edge of 31 and 33-35.
#include "coverage/covergroup.hpp"

namespace normgen::coverage {

Covergroup make_handshake();

// (34, 35) changed from `from` to `to` (each 2 * pin 34 + pin 35).
void sample_handshake_transition(int from, int to);
// 35 fell with 34 low: after the line's strobes, or with none (a line that strobed nothing); or
// during a reset pulse on 33, after some strobes or before the first.
enum class BusyFall { without_strobe, after_last_strobe, by_reset_mid_line, by_reset_before_strobe };
void sample_busy_fall(BusyFall how);
enum class LineStart { first, back_to_back, after_reset };
void sample_line_start(LineStart how);
void sample_start(bool while_busy);

}  // namespace normgen::coverage
