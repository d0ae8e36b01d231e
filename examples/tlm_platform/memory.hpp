#pragma once
// A RAM target: the CPU copies each line's normals here, as a frame buffer would receive them.
#include <systemc>
#include <tlm>
#include <tlm_utils/simple_target_socket.h>

#include <vector>

struct Memory : sc_core::sc_module {
    tlm_utils::simple_target_socket<Memory> socket{"socket"};

    Memory(sc_core::sc_module_name name, std::size_t bytes);

private:
    void b_transport(tlm::tlm_generic_payload& tx, sc_core::sc_time& delay);
    std::vector<unsigned char> bytes_;
};
