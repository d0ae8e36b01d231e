#pragma once
// The fuzzer's payloads and the response the register map (docs/tlm.md, "Base protocol") defines
// for each: the oracle every b_transport of tb/tests/tlm/fuzz_test.cpp is held to.
#include <systemc>
#include <tlm>

#include <cstdint>
#include <vector>

#include <normgen/tlm/register_map.hpp>

namespace normgen::fuzz {

namespace reg = tlm_model::reg;
namespace bits = tlm_model::status_bits;
namespace ctl = tlm_model::control_bits;
using sc_core::SC_NS;
using sc_core::sc_time;

inline constexpr std::size_t buffer_size = 1 << 16;
inline constexpr std::size_t canary_span = reg::block_size + 256;  // checked after every access
inline constexpr unsigned char canary = 0xA5;

inline bool in_window(std::uint64_t a) { return a >= reg::result_block && a < reg::size; }
inline bool mapped(std::uint64_t a) { return a < reg::registers_end || in_window(a); }

inline bool writable(std::uint64_t a) {
    return a == reg::control || (a >= reg::n0_base && a < reg::cos_lo) || a == reg::cos_lo || a == reg::cos_hi ||
           a == reg::count;
}
inline bool is_input(std::uint64_t a) { return a != reg::control && writable(a); }

struct Payload {
    tlm::tlm_command command = tlm::TLM_READ_COMMAND;
    std::uint64_t address = 0;
    std::uint32_t value = 0;
    unsigned int length = 4, streaming_width = 4;
    bool null_data = false;
    bool has_byte_enables = false;
    std::vector<unsigned char> byte_enables;
    sc_time delay;
};

inline bool is_block_read(const Payload& p) {
    return p.command == tlm::TLM_READ_COMMAND && p.address == reg::result_block;
}

// The response docs/tlm.md ("Base protocol") defines, before any START-specific outcome and
// before a RESULT_BLOCK burst finds enough normals in the FIFO.
inline tlm::tlm_response_status defined_response(const Payload& p) {
    const bool block = in_window(p.address);
    if (!mapped(p.address) || p.address % 4 || (block && p.address != reg::result_block))
        return tlm::TLM_ADDRESS_ERROR_RESPONSE;
    if (p.command == tlm::TLM_READ_COMMAND && p.address == reg::control) return tlm::TLM_COMMAND_ERROR_RESPONSE;
    if (p.command == tlm::TLM_WRITE_COMMAND && (block || !writable(p.address))) return tlm::TLM_COMMAND_ERROR_RESPONSE;
    if (p.command == tlm::TLM_IGNORE_COMMAND) return tlm::TLM_OK_RESPONSE;
    if (p.null_data) return tlm::TLM_GENERIC_ERROR_RESPONSE;
    const bool length_ok =
        block ? p.length > 0 && p.length % reg::block_record == 0 && p.length <= reg::block_size : p.length == 4;
    if (!length_ok || p.streaming_width < p.length) return tlm::TLM_BURST_ERROR_RESPONSE;
    if (p.has_byte_enables) {
        if (p.byte_enables.empty()) return tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE;
        for (unsigned int i = 0; i < p.length; ++i)
            if (p.byte_enables[i % p.byte_enables.size()] != TLM_BYTE_ENABLED)
                return tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE;
    }
    return tlm::TLM_OK_RESPONSE;
}

}  // namespace normgen::fuzz
