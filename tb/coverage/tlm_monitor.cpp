#include "coverage/tlm_monitor.hpp"

#include <normgen/tlm/register_map.hpp>
#include "coverage/model.hpp"
#include "coverage/tlm.hpp"

namespace normgen::coverage {

namespace reg = tlm_model::reg;

TlmMonitor::TlmMonitor(tlm_model::RegisterTarget& target) : target_(target) {
    if (active()) target.add_monitor(*this);
}

void TlmMonitor::write(const tlm_model::RegisterAccess& access) {
    const tlm::tlm_generic_payload& tx = *access.tx;
    // A register was read or written only when the target answered OK (an error response changes
    // nothing but a burst's underflow bit, which the FIFO's bins do not count).
    if (tx.is_response_ok() && tx.get_command() != tlm::TLM_IGNORE_COMMAND) {
        const auto address = static_cast<std::uint32_t>(tx.get_address());
        std::uint32_t value = 0;
        if (address == reg::result_block) {
            sample_tlm_block(tx.get_data_length() / reg::block_record);
        } else {
            const unsigned char* d = tx.get_data_ptr();
            value =
                std::uint32_t{d[0]} | std::uint32_t{d[1]} << 8 | std::uint32_t{d[2]} << 16 | std::uint32_t{d[3]} << 24;
        }
        sample_tlm_access(tx.is_write(), address, value);
        if (tx.is_write() && address == reg::control && value & tlm_model::control_bits::start)
            sample_tlm_start(access.start_refused);
    }
    const bool overflow = access.status & tlm_model::status_bits::fifo_overflow;
    sample_tlm_fifo(target_.fifo_level(), target_.fifo_depth(), overflow && !overflow_seen_);
    overflow_seen_ = overflow;
}

}  // namespace normgen::coverage
