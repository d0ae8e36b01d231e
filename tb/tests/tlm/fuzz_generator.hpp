#pragma once
// Seeded random payloads: addresses mapped, unaligned, past the map or anywhere in 64 bits, every
// command, data length, streaming width and byte-enable pattern, and CONTROL writes in any mix.
#include <cstdint>
#include <iterator>
#include <random>

#include "tests/tlm/fuzz_payload.hpp"

namespace normgen::fuzz {

class Generator {
public:
    Generator(std::uint64_t seed, bool short_counts) : rng_(seed), short_counts_(short_counts) {}

    Payload next() {
        Payload p;
        const int c = pick(20);
        p.command = c < 9 ? tlm::TLM_READ_COMMAND : c < 18 ? tlm::TLM_WRITE_COMMAND : tlm::TLM_IGNORE_COMMAND;
        p.address = address();
        p.value = value(p.address);
        if (p.address == reg::result_block && pick(10) < 9) {
            p.length = p.streaming_width = reg::block_record * static_cast<unsigned int>(1 + pick(pick(8) ? 4 : 200));
        } else if (p.address == reg::result_block) {
            static const unsigned int lengths[] = {0,          4, 8, 24, 33, 48, reg::block_size, reg::block_size + 32,
                                                   0xFFFFFFE0u};
            p.length = lengths[pick(std::size(lengths))];
            p.streaming_width = pick(2) ? p.length : reg::block_record * static_cast<unsigned int>(pick(3));
        } else if (pick(10) < 9) {
            p.length = p.streaming_width = 4;
        } else {
            static const unsigned int lengths[] = {0, 1, 2, 3, 5, 8, 12, 16, 4096, buffer_size, 0xFFFFFFFFu};
            p.length = lengths[pick(std::size(lengths))];
            p.streaming_width = pick(2) ? p.length : static_cast<unsigned int>(pick(10));
        }
        if (pick(20) == 0) p.streaming_width = static_cast<unsigned int>(pick(8));  // streaming on a good length
        p.null_data = pick(50) == 0;
        if (pick(6) == 0) {
            p.has_byte_enables = true;
            const std::size_t n = pick(9);
            for (std::size_t i = 0; i < n; ++i) {
                const int b = pick(4);
                p.byte_enables.push_back(b < 2    ? TLM_BYTE_ENABLED
                                         : b == 2 ? TLM_BYTE_DISABLED
                                                  : static_cast<unsigned char>(pick(256)));
            }
        }
        p.delay = sc_time(static_cast<double>(pick(4) == 0 ? pick(2000) : 0), SC_NS);
        return p;
    }

    std::size_t pick(std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_); }
    std::uint32_t word() { return static_cast<std::uint32_t>(rng_()); }

private:
    std::uint64_t address() {
        static const std::uint32_t line_registers[] = {reg::control,      reg::control,     reg::control,
                                                       reg::wait_result,  reg::done,        reg::status,
                                                       reg::result_index, reg::result_base, reg::result_block};
        const int kind = static_cast<int>(pick(20));
        if (kind < 6) return line_registers[pick(std::size(line_registers))];  // drive and read lines
        if (kind < 13) return 4 * pick(reg::registers_end / 4 + 1);  // any register, or the reserved word
        if (kind < 14) return reg::result_block + 4 * pick(reg::block_size / 4);  // in the window
        if (kind < 16) return pick(reg::result_block + 8) | (1 + pick(3));  // unaligned, in and around the registers
        if (kind < 18) return reg::size + 4 * pick(256);  // just past the map
        return rng_();  // anywhere
    }

    std::uint32_t value(std::uint64_t address) {
        if (address == reg::count) return short_counts_ || pick(50) ? static_cast<std::uint32_t>(pick(40)) : word();
        if (address != reg::control) return pick(3) ? word() : static_cast<std::uint32_t>(pick(8));
        std::uint32_t v = 0;
        if (pick(3) == 0) v |= ctl::start;
        if (pick(12) == 0) v |= ctl::reset;
        if (pick(3) == 0) v |= ctl::pop;
        if (pick(8) == 0) v |= word() & ~(ctl::start | ctl::reset | ctl::pop);  // undefined bits: ignored
        return v;
    }

    std::mt19937_64 rng_;
    bool short_counts_;
};

}  // namespace normgen::fuzz
