#include "memory.hpp"

#include <cstring>

Memory::Memory(sc_core::sc_module_name name, std::size_t bytes) : sc_module(name), bytes_(bytes) {
    socket.register_b_transport(this, &Memory::b_transport);
}

void Memory::b_transport(tlm::tlm_generic_payload& tx, sc_core::sc_time& delay) {
    const sc_dt::uint64 address = tx.get_address();
    const unsigned length = tx.get_data_length();
    if (address + length > bytes_.size() || tx.get_byte_enable_ptr() || tx.get_streaming_width() < length) {
        tx.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
        return;
    }
    if (tx.is_read()) std::memcpy(tx.get_data_ptr(), &bytes_[address], length);
    if (tx.is_write()) std::memcpy(&bytes_[address], tx.get_data_ptr(), length);
    delay += sc_core::sc_time(10, sc_core::SC_NS);
    tx.set_response_status(tlm::TLM_OK_RESPONSE);
}
