#include "bus.hpp"

#include <normgen/tlm/register_map.hpp>

Bus::Bus(sc_core::sc_module_name name) : sc_module(name) { cpu_side.register_b_transport(this, &Bus::b_transport); }

void Bus::b_transport(tlm::tlm_generic_payload& tx, sc_core::sc_time& delay) {
    const sc_dt::uint64 address = tx.get_address();
    auto forward = [&](auto& socket, std::uint64_t base) {
        tx.set_address(address - base);
        socket->b_transport(tx, delay);
        tx.set_address(address);
    };
    if (address >= ram_base && address < ram_base + ram_size) forward(to_ram, ram_base);
    else if (address >= normgen_base && address < normgen_base + normgen::tlm_model::reg::size)
        forward(to_normgen, normgen_base);
    else tx.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
}
