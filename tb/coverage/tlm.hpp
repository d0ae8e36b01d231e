#pragma once
// Covergroup `tlm`: each register read and written through the TLM socket, the result FIFO's
// state (empty, partial, full, overflowed), RESULT_BLOCK burst sizes, START accepted or refused,
// and temporal decoupling on or off (docs/coverage.md, docs/tlm.md). Sampled at the register
// targets by coverage::TlmMonitor (coverage/tlm_monitor.hpp), which sees every transaction of any
// initiator; decoupling by the line initiator, which is what decouples.
#include <cstdint>

#include "coverage/covergroup.hpp"

namespace normgen::coverage {

Covergroup make_tlm();

void sample_tlm_access(bool write, std::uint32_t address, std::uint32_t value);
// The FIFO's level and depth after an access; `overflowed`: FIFO_OVERFLOW rose since the access before.
void sample_tlm_fifo(std::uint64_t level, std::uint64_t fifo_depth, bool overflowed);
void sample_tlm_block(std::uint32_t records);
void sample_tlm_start(bool refused);
void sample_tlm_decoupling(bool quantum);

}  // namespace normgen::coverage
