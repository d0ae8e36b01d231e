#pragma once
// The platform's bus: one target socket for the CPU, one initiator socket per address window.
// It forwards a transaction with the window's base taken off the address and puts it back after.
#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>

#include <cstdint>

struct Bus : sc_core::sc_module {
    static constexpr std::uint64_t ram_base = 0x0000'0000, ram_size = 0x1'0000;
    static constexpr std::uint64_t normgen_base = 0x4000'0000;

    tlm_utils::simple_target_socket<Bus> cpu_side{"cpu_side"};
    tlm_utils::simple_initiator_socket<Bus> to_ram{"to_ram"};
    tlm_utils::simple_initiator_socket<Bus> to_normgen{"to_normgen"};

    explicit Bus(sc_core::sc_module_name name);

private:
    void b_transport(tlm::tlm_generic_payload& tx, sc_core::sc_time& delay);
};
