#pragma once
// Raw generic-payload access to both targets (the TLM model and the pin transactor) from one
// thread, for the base-protocol and register tests: each test elaborates both once and runs its
// body against each in turn.
#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>

#include <functional>
#include <string>
#include <vector>

#include <normgen/tlm/normals_tlm_model.hpp>
#include "tlm/pin_transactor.hpp"
#include <normgen/tlm/register_map.hpp>

namespace normgen::test {

struct Access {
    Access(tlm::tlm_command c, sc_dt::uint64 a, std::uint32_t v = 0, unsigned int len = 4, unsigned int width = 4,
           std::vector<unsigned char> enables = {})
        : command(c), address(a), value(v), length(len), streaming_width(width), byte_enables(std::move(enables)) {}
    tlm::tlm_command command;
    sc_dt::uint64 address;
    std::uint32_t value;
    unsigned int length, streaming_width;
    std::vector<unsigned char> byte_enables;  // empty: no byte-enable pointer
    bool null_data = false;
};

class Probe : public sc_core::sc_module {
public:
    tlm_utils::simple_initiator_socket<Probe> socket;
    const std::string target_name;

    Probe(sc_core::sc_module_name name, std::string target)
        : sc_module(name), socket("socket"), target_name(std::move(target)) {}

    // One b_transport; the delay it returns is waited out. `a.value` is updated by reads.
    tlm::tlm_response_status transact(Access& a);
    std::uint32_t read(std::uint32_t address);
    tlm::tlm_response_status write(std::uint32_t address, std::uint32_t value);
    // One b_transport of data.size() bytes (RESULT_BLOCK bursts); streaming width 0: data.size().
    tlm::tlm_response_status burst(tlm::tlm_command command, sc_dt::uint64 address, std::vector<unsigned char>& data,
                                   unsigned int streaming_width = 0, const std::vector<unsigned char>& enables = {},
                                   bool null_data = false);
    unsigned int debug(tlm::tlm_command command, std::uint32_t address, unsigned char* data, unsigned int length);
    std::uint32_t debug_read(std::uint32_t address);
    void write_line(const ref::LineSetup& line);  // the input registers
};

// Elaborates both targets for `config`, runs `body` on each in one thread, then stops.
void run_on_both(const DeviceConfig& config, const std::function<void(Probe&)>& body, std::uint64_t fifo_depth = 0,
                 sc_core::sc_time clock_period = sc_core::sc_time(100, sc_core::SC_NS));

}  // namespace normgen::test
