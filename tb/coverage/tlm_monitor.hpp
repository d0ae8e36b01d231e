#pragma once
// The monitor of covergroup `tlm` at a register target: it samples every b_transport the target
// answers, whichever initiator made it (the TLM test sequence, the register-map tests' probe, the
// fuzzer), from the register map's side: what was read and written, the FIFO's state after each
// access, RESULT_BLOCK burst sizes and START accepted or refused (docs/coverage.md).
#include <tlm>

#include <normgen/tlm/register_target.hpp>

namespace normgen::coverage {

class TlmMonitor : public tlm::tlm_analysis_if<tlm_model::RegisterAccess> {
public:
    // Subscribes to `target` when this process samples coverage (coverage::active()); otherwise it
    // does nothing and the target makes no record of its accesses.
    explicit TlmMonitor(tlm_model::RegisterTarget& target);

    void write(const tlm_model::RegisterAccess& access) override;

private:
    const tlm_model::RegisterTarget& target_;
    bool overflow_seen_ = false;  // STATUS.FIFO_OVERFLOW after the previous access: the bin counts its rises
};

}  // namespace normgen::coverage
