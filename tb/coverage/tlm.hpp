#pragma once
// Covergroup `tlm`: each register read and written through the TLM socket, the result FIFO's
// state (empty, partial, full, overflowed), RESULT_BLOCK burst sizes, START accepted or refused,
// and temporal decoupling on or off (docs/coverage.md, docs/tlm.md). Sampled by the line
// initiator, which makes every transaction of the TLM test sequence.
#include <cstdint>
#include <optional>

#include "coverage/covergroup.hpp"

namespace normgen::coverage {

Covergroup make_tlm();

void sample_tlm_access(bool write, std::uint32_t address, std::uint32_t value);
// The FIFO's level (from STATUS, or DONE's count on the block path) and overflow bit;
// `fifo_depth` when the initiator has read FIFO_DEPTH (without it, partial and full are not told apart).
void sample_tlm_fifo(std::uint64_t level, bool overflowed, std::optional<std::uint64_t> fifo_depth);
void sample_tlm_block(std::uint32_t records);
void sample_tlm_start(bool refused);
void sample_tlm_decoupling(bool quantum);

}  // namespace normgen::coverage
