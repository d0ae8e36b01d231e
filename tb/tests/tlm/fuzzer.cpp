#include "tests/tlm/fuzzer.hpp"

#include <gtest/gtest.h>

#include <systemc>
#include <tlm_utils/simple_initiator_socket.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <iostream>
#include <memory>
#include <vector>

#include "tests/tlm/fuzz_generator.hpp"
#include "tests/tlm/fuzz_shadow.hpp"
#include <normgen/tlm/normals_tlm_model.hpp>
#include "tlm/pin_transactor.hpp"
#include <normgen/pin/process.hpp>
#include <normgen/tlm/line_setup_writes.hpp>
#include <normgen/ref/reference_line.hpp>
#include <normgen/tlm/supported_config.hpp>

namespace normgen::fuzz {

namespace {
class Fuzzer : public sc_core::sc_module {
public:
    tlm_utils::simple_initiator_socket<Fuzzer> socket;

    Fuzzer(sc_core::sc_module_name name, const FuzzOptions& o)
        : sc_module(name),
          socket("socket"),
          options_(o),
          shadow_(o.config),
          generator_(o.seed, o.pin_transactor),
          unsupported_(!tlm_model::unsupported_reason(o.config).empty()),
          buffer_(buffer_size) {
        pin::spawn_thread(*this, &Fuzzer::run, "run");
    }
    const FuzzTally& tally() const { return tally_; }

private:
    void run() {
        for (long long k = 0; k < options_.transactions && !testing::Test::HasFatalFailure(); ++k) {
            if (generator_.pick(20) == 0) debug_access();
            else access(generator_.next());
        }
        clean_line();
        sc_core::sc_stop();
    }

    void fill_canary() { std::fill(buffer_.begin(), buffer_.begin() + canary_span, canary); }
    bool canary_from(std::size_t first) const {
        for (std::size_t i = first; i < canary_span; ++i)
            if (buffer_[i] != canary) return false;
        return true;
    }

    // One b_transport; returns the response and, for an OK read, the word read.
    tlm::tlm_response_status transact(const Payload& p, std::uint32_t& read_value) {
        fill_canary();
        for (int i = 0; i < 4; ++i) buffer_[i] = static_cast<unsigned char>(p.value >> (8 * i));
        tlm::tlm_generic_payload tx;
        tx.set_command(p.command);
        tx.set_address(p.address);
        tx.set_data_ptr(p.null_data ? nullptr : buffer_.data());
        tx.set_data_length(p.length);
        tx.set_streaming_width(p.streaming_width);
        std::vector<unsigned char> enables = p.byte_enables;
        tx.set_byte_enable_ptr(p.has_byte_enables ? (enables.empty() ? empty_enables() : enables.data()) : nullptr);
        tx.set_byte_enable_length(static_cast<unsigned int>(enables.size()));
        tx.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
        sc_time delay = p.delay;
        socket->b_transport(tx, delay);
        wait(delay);
        read_value = std::uint32_t{buffer_[0]} | std::uint32_t{buffer_[1]} << 8 | std::uint32_t{buffer_[2]} << 16 |
                     std::uint32_t{buffer_[3]} << 24;
        const bool delivered = is_block_read(p) && tx.get_response_status() == tlm::TLM_OK_RESPONSE;
        EXPECT_TRUE(canary_from(delivered ? p.length : 4))
            << "bytes past the data were touched at address " << p.address;
        if (p.command != tlm::TLM_READ_COMMAND || tx.get_response_status() != tlm::TLM_OK_RESPONSE) {
            EXPECT_EQ(read_value, p.value) << "a refused or non-read access changed the data, address " << p.address;
        }
        return tx.get_response_status();
    }

    void access(const Payload& p) {
        ++tally_.transactions;
        tlm::tlm_response_status defined = defined_response(p);
        // A burst finds at least the normals a debugger sees now (only this initiator pops), and at a
        // zero delay exactly those; one annotated later than now may find more.
        const bool burst = defined == tlm::TLM_OK_RESPONSE && is_block_read(p);
        const std::uint64_t records = p.length / reg::block_record;
        if (burst && p.delay == sc_core::SC_ZERO_TIME && records > fifo_level())
            defined = tlm::TLM_GENERIC_ERROR_RESPONSE;
        const bool either = burst && p.delay != sc_core::SC_ZERO_TIME && records > fifo_level();
        std::uint32_t got = 0;
        const tlm::tlm_response_status response = transact(p, got);
        if (burst && response == tlm::TLM_GENERIC_ERROR_RESPONSE) {
            ++tally_.burst_underflows;
            EXPECT_NE(debug_read(reg::status) & bits::fifo_underflow, 0u) << "a burst short of normals is an underflow";
            if (either) defined = response;
        }
        ASSERT_TRUE(response >= tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE && response <= tlm::TLM_OK_RESPONSE) << response;
        ++tally_.by_status[index_of(response)];
        const bool start = p.command == tlm::TLM_WRITE_COMMAND && p.address == reg::control && (p.value & ctl::start);
        if (defined == tlm::TLM_OK_RESPONSE && start) ++tally_.starts;
        if (defined == tlm::TLM_OK_RESPONSE && start && unsupported_ && !options_.pin_transactor) {
            // The TLM model declines to imitate a control unit that cannot work.
            EXPECT_EQ(response, tlm::TLM_GENERIC_ERROR_RESPONSE);
            ++tally_.generic_starts;
        } else {
            ASSERT_EQ(response, defined) << "command " << p.command << " address 0x" << std::hex << p.address
                                         << std::dec << " length " << p.length << " streaming width "
                                         << p.streaming_width << " byte enables " << p.byte_enables.size()
                                         << " null data " << p.null_data;
        }
        if (response != tlm::TLM_OK_RESPONSE || p.command == tlm::TLM_IGNORE_COMMAND) return;
        ++tally_.ok;
        if (burst) {
            ++tally_.bursts;
            check_records(records);
            return;
        }
        if (p.command == tlm::TLM_WRITE_COMMAND) {
            shadow_.write(p.address, p.value);
            if (p.address == reg::control && (p.value & ctl::reset)) ++tally_.resets;
            if (p.address == reg::control && (p.value & ctl::reset) && !(p.value & (ctl::pop | ctl::start))) {
                EXPECT_EQ(debug_read(reg::status) & ~bits::config_error, 0u) << "RESET leaves nothing behind";
            }
            return;
        }
        check_read(p.address, got);
    }

    void check_read(std::uint64_t a, std::uint32_t v) {
        const DeviceConfig& c = options_.config;
        if (is_input(a)) {
            EXPECT_EQ(v, shadow_.read(a)) << "input register 0x" << std::hex << a;
        }
        if (a == reg::id) {
            EXPECT_EQ(v, tlm_model::id_value);
        }
        if (a == reg::config_widths) {
            EXPECT_EQ(v, static_cast<std::uint32_t>(c.arith.width | c.arith.cos_width << 8 | c.counter_width << 16));
        }
        if (a == reg::config_variant) {
            EXPECT_EQ(v, tlm_model::variant_register(c));
        }
        if (a == reg::status) {
            const std::uint32_t level = v >> bits::fifo_level_shift;
            EXPECT_EQ((v & bits::fifo_not_empty) != 0, level > 0) << std::hex << v;
            EXPECT_EQ((v & bits::config_error) != 0, unsupported_) << std::hex << v;
            EXPECT_LE(level, depth());
            EXPECT_EQ(v & 0xFF00u, 0u) << "undefined STATUS bits";
        }
        if (a == reg::wait_result) {
            EXPECT_LE(v, depth());
        }
        if (a == reg::strobes || a == reg::done) {
            EXPECT_LE(v, std::uint64_t{1} << c.counter_width);
        }
        if (a == reg::result_index && v != 0) {
            EXPECT_GE(v, 2u);
            EXPECT_LE(v, 1 + (std::uint64_t{1} << c.counter_width));
        }
    }

    // Every record a burst delivered: a pixel index a line can have and W-bit codes, sign-extended.
    void check_records(std::uint64_t records) {
        const DeviceConfig& c = options_.config;
        auto field = [this](std::size_t at) {
            std::uint64_t v = 0;
            for (int i = 7; i >= 0; --i) v = v << 8 | buffer_[at + static_cast<std::size_t>(i)];
            return v;
        };
        for (std::size_t r = 0; r < records * reg::block_record; r += reg::block_record) {
            for (std::size_t axis = 0; axis < 3; ++axis) {
                const auto code = static_cast<ref::code_t>(field(r + 8 * axis));
                EXPECT_EQ(ref::from_raw(static_cast<std::uint64_t>(code), c.arith.width), code) << "record " << r / 32;
            }
            const std::uint64_t t = field(r + 24);
            EXPECT_GE(t, 2u);
            EXPECT_LE(t, 1 + (std::uint64_t{1} << c.counter_width));
        }
    }

    std::uint64_t fifo_level() { return debug_read(reg::wait_result); }  // WAIT_RESULT's value: not saturated at 0xFFFF
    unsigned char* empty_enables() { return buffer_.data() + canary_span; }  // a byte-enable pointer of length 0

    std::uint64_t depth() const {
        return options_.fifo_depth ? options_.fifo_depth : std::uint64_t{1} << options_.config.counter_width;
    }

    std::uint32_t debug_read(std::uint64_t a) {
        unsigned char d[4] = {};
        tlm::tlm_generic_payload tx;
        tx.set_command(tlm::TLM_READ_COMMAND);
        tx.set_address(a);
        tx.set_data_ptr(d);
        tx.set_data_length(4);
        EXPECT_EQ(socket->transport_dbg(tx), 4u);
        return std::uint32_t{d[0]} | std::uint32_t{d[1]} << 8 | std::uint32_t{d[2]} << 16 | std::uint32_t{d[3]} << 24;
    }

    // transport_dbg with any address, length and command: it transfers whole words of readable
    // (read) or input (write) registers from the address on, and stops at the first it cannot.
    void debug_access() {
        ++tally_.debug;
        const Payload p = generator_.next();
        const unsigned int length = std::min<unsigned int>(p.length, 200);
        fill_canary();
        tlm::tlm_generic_payload tx;
        tx.set_command(p.command);
        tx.set_address(p.address);
        tx.set_data_ptr(p.null_data ? nullptr : buffer_.data());
        tx.set_data_length(length);
        tx.set_byte_enable_ptr(p.has_byte_enables && !p.byte_enables.empty() ? empty_enables() : nullptr);
        const std::uint64_t level = fifo_level();
        const unsigned int n = socket->transport_dbg(tx);
        // Readable words, the window up to the FIFO level; input registers for writes.
        auto debug_readable = [level](std::uint64_t a) {
            return in_window(a) ? (a - reg::result_block) / reg::block_record < level : a != reg::control;
        };
        unsigned int words = 0;
        if (!p.null_data && p.address % 4 == 0 && length % 4 == 0 && !tx.get_byte_enable_ptr() &&
            p.command != tlm::TLM_IGNORE_COMMAND)
            for (std::uint64_t a = p.address; words * 4 < length && mapped(a); a += 4, ++words)
                if (p.command == tlm::TLM_READ_COMMAND ? !debug_readable(a) : !is_input(a)) break;
        EXPECT_EQ(n, 4 * words) << "debug command " << p.command << " address " << p.address << " length " << length;
        if (p.command == tlm::TLM_READ_COMMAND) {
            EXPECT_TRUE(canary_from(n)) << "debug read past its count";
        }
        if (p.command == tlm::TLM_WRITE_COMMAND)
            for (unsigned int i = 0; i < n; i += 4)
                shadow_.write(p.address + i, std::uint32_t{buffer_[i]} | std::uint32_t{buffer_[i + 1]} << 8 |
                                                 std::uint32_t{buffer_[i + 2]} << 16 |
                                                 std::uint32_t{buffer_[i + 3]} << 24);
    }

    std::uint32_t read(std::uint32_t a) {
        Payload p;
        p.address = a;
        std::uint32_t v = 0;
        EXPECT_EQ(transact(p, v), tlm::TLM_OK_RESPONSE) << a;
        return v;
    }
    void write(std::uint32_t a, std::uint32_t v) {
        Payload p;
        p.command = tlm::TLM_WRITE_COMMAND;
        p.address = a;
        p.value = v;
        std::uint32_t ignored = 0;
        EXPECT_EQ(transact(p, ignored), tlm::TLM_OK_RESPONSE) << a;
    }

    // After the fuzz: RESET, one clean line, every normal equal to the reference.
    void clean_line() {
        if (unsupported_) return;
        write(reg::control, ctl::reset);
        const ref::LineSetup line = ref::setup_line({0, 0.6, 0.8}, {0.8, 0, -0.6}, 16, options_.config);
        tlm_model::write_line_setup(line, [this](std::uint32_t offset, std::uint32_t value) { write(offset, value); });
        write(reg::control, ctl::start);
        const long long strobes = options_.config.variant.strobes_per_line(line.pixels);
        const auto expected = ref::reference_line(line, options_.config.arith, strobes);
        std::size_t k = 0;
        while (read(reg::wait_result) != 0) {
            ASSERT_LT(k, expected.size());
            EXPECT_EQ(read(reg::result_index), static_cast<std::uint32_t>(expected[k].t));
            for (int i = 0; i < 3; ++i) {
                const std::uint64_t lo = read(reg::lo(reg::result_base, i)),
                                    hi = read(reg::lo(reg::result_base, i) + 4);
                EXPECT_EQ(ref::from_raw(lo | hi << 32, options_.config.arith.width), expected[k].code[i])
                    << k << " " << i;
            }
            write(reg::control, ctl::pop);
            ++k;
        }
        EXPECT_EQ(read(reg::done), static_cast<std::uint32_t>(strobes));
        EXPECT_EQ(k, expected.size());
        EXPECT_EQ(
            read(reg::status) & (bits::fifo_overflow | bits::fifo_underflow | bits::start_refused | bits::timeout), 0u);
    }

    FuzzOptions options_;
    Shadow shadow_;
    Generator generator_;
    bool unsupported_;
    std::vector<unsigned char> buffer_;
    FuzzTally tally_;
};
}  // namespace

FuzzTally run_fuzzer(const FuzzOptions& o) {
    sc_core::sc_report_handler::set_actions(sc_core::SC_ERROR, sc_core::SC_LOG);  // declined STARTs: counted below
    sc_core::sc_report_handler::set_actions(sc_core::SC_WARNING, sc_core::SC_LOG);
    sc_core::sc_report_handler::set_actions("/OSCI/SystemC", sc_core::SC_INFO, sc_core::SC_DO_NOTHING);
    const sc_time clock(100, SC_NS);
    std::unique_ptr<tlm_model::RegisterTarget> target;
    if (o.pin_transactor)
        target =
            std::make_unique<tb::PinTransactor>("target", o.config, clock, tlm_model::SequenceTiming{}, o.fifo_depth);
    else
        target = std::make_unique<tlm_model::NormalsTlmModel>("target", o.config, clock, tlm_model::SequenceTiming{},
                                                              o.fifo_depth);
    Fuzzer fuzzer("fuzzer", o);
    fuzzer.socket.bind(target->socket);
    const auto start = std::chrono::steady_clock::now();
    sc_core::sc_start();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const FuzzTally& t = fuzzer.tally();
    std::cout << "fuzz: " << t.transactions << " b_transport + " << t.debug << " transport_dbg in " << seconds
              << " s wall, " << sc_core::sc_time_stamp().to_string() << " simulated; " << t.ok << " OK, " << t.starts
              << " STARTs, " << t.resets << " RESETs, " << t.bursts << " bursts (" << t.burst_underflows
              << " short of normals); responses";
    for (std::size_t i = 0; i < t.by_status.size(); ++i) std::cout << ' ' << t.by_status[i];
    std::cout << " (OK, INCOMPLETE, GENERIC, ADDRESS, COMMAND, BURST, BYTE_ENABLE)\n";
    EXPECT_EQ(static_cast<long long>(sc_core::sc_report_handler::get_count(sc_core::SC_ERROR)), t.generic_starts);
    return t;
}

}  // namespace normgen::fuzz
