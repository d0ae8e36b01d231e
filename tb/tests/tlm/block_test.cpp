// The RESULT_BLOCK burst window on both targets (docs/tlm.md): every error response it adds,
// that a refused burst changes nothing (and a burst the FIFO cannot satisfy only sets
// FIFO_UNDERFLOW), that a burst pops the oldest normals as the word registers show them, that it
// sees only the normals strobed before its time, and that debug reads of it pop nothing.
#include <gtest/gtest.h>

#include <algorithm>

#include <normgen/tlm/line_timing.hpp>
#include "tests/tlm/probe.hpp"
#include <normgen/ref/reference_line.hpp>

using namespace normgen;
using sc_core::sc_time;
using test::Access;
using test::Probe;
using tlm::TLM_READ_COMMAND;
namespace reg = tlm_model::reg;
namespace bits = tlm_model::status_bits;
namespace control = tlm_model::control_bits;

namespace {
constexpr unsigned char canary = 0xA5;
const sc_time period(100, sc_core::SC_NS);

DeviceConfig corrected() { return DeviceConfig::preset("corrected"); }
ref::LineSetup line_of(long long pixels) {
    return ref::setup_line({0.2, -0.3, 0.9}, {0.8, 0.5, -0.1}, pixels, corrected());
}
std::vector<ref::ReferenceNormal> reference(const ref::LineSetup& line) {
    return ref::reference_line(line, corrected().arith, line.counter + 1);
}

std::vector<tlm_model::ResultEntry> decode(const std::vector<unsigned char>& data, std::size_t bytes) {
    auto field = [&](std::size_t at) {
        std::uint64_t v = 0;
        for (int i = 7; i >= 0; --i) v = v << 8 | data[at + static_cast<std::size_t>(i)];
        return v;
    };
    std::vector<tlm_model::ResultEntry> out;
    for (std::size_t r = 0; r + reg::block_record <= bytes; r += reg::block_record) {
        tlm_model::ResultEntry e;
        for (int c = 0; c < 3; ++c) e.code[c] = static_cast<ref::code_t>(field(r + 8 * static_cast<std::size_t>(c)));
        e.t = static_cast<long long>(field(r + 24));
        out.push_back(e);
    }
    return out;
}

// k records from the window; empty on an error response.
std::vector<tlm_model::ResultEntry> burst(Probe& p, std::size_t k,
                                          tlm::tlm_response_status expected = tlm::TLM_OK_RESPONSE) {
    std::vector<unsigned char> data(k * reg::block_record, canary);
    EXPECT_EQ(p.burst(TLM_READ_COMMAND, reg::result_block, data), expected) << p.target_name << " " << k << " records";
    return expected == tlm::TLM_OK_RESPONSE ? decode(data, data.size()) : std::vector<tlm_model::ResultEntry>{};
}

void expect_entries(const std::vector<tlm_model::ResultEntry>& got, const std::vector<ref::ReferenceNormal>& expected,
                    std::size_t first, const std::string& who) {
    ASSERT_LE(first + got.size(), expected.size()) << who;
    for (std::size_t k = 0; k < got.size(); ++k) {
        EXPECT_EQ(got[k].t, expected[first + k].t) << who << " record " << k;
        EXPECT_EQ(got[k].code, expected[first + k].code) << who << " record " << k;
    }
}

std::uint32_t level(Probe& p) { return p.read(reg::status) >> bits::fifo_level_shift; }

// A line of `pixels` run to DONE: its normals wait in the FIFO.
void run_to_done(Probe& p, const ref::LineSetup& line) {
    p.write_line(line);
    ASSERT_EQ(p.write(reg::control, control::start), tlm::TLM_OK_RESPONSE);
    ASSERT_EQ(p.read(reg::done), static_cast<std::uint32_t>(line.counter + 1)) << p.target_name;
}
}  // namespace

TEST(Block, EveryErrorResponseAndARefusedBurstChangesNothing) {
    const ref::LineSetup line = line_of(8);  // 6 normals
    test::run_on_both(corrected(), [&](Probe& p) {
        run_to_done(p, line);
        ASSERT_EQ(level(p), 6u) << p.target_name;
        auto untouched = [&](tlm::tlm_command command, sc_dt::uint64 address, std::size_t length, unsigned int width,
                             const std::vector<unsigned char>& enables, tlm::tlm_response_status expected,
                             bool null_data = false) {
            std::vector<unsigned char> data(length, canary);
            EXPECT_EQ(p.burst(command, address, data, width, enables, null_data), expected)
                << p.target_name << " command " << command << " address " << address << " length " << length
                << " width " << width;
            EXPECT_EQ(std::count(data.begin(), data.end(), canary), static_cast<std::ptrdiff_t>(length))
                << "data touched";
        };
        using tlm::TLM_WRITE_COMMAND;
        // Inside the window but not at its start, the reserved word, past the map.
        for (sc_dt::uint64 a :
             {sc_dt::uint64{reg::result_block + 4}, sc_dt::uint64{reg::result_block + 32},
              sc_dt::uint64{reg::size - 32}, sc_dt::uint64{reg::registers_end}, sc_dt::uint64{reg::size}})
            untouched(TLM_READ_COMMAND, a, 32, 0, {}, tlm::TLM_ADDRESS_ERROR_RESPONSE);
        untouched(TLM_WRITE_COMMAND, reg::result_block, 32, 0, {}, tlm::TLM_COMMAND_ERROR_RESPONSE);
        untouched(TLM_READ_COMMAND, reg::result_block, 32, 0, {}, tlm::TLM_GENERIC_ERROR_RESPONSE, true);
        // Not whole records, more than the window, or streaming.
        for (std::size_t length : {4u, 8u, 24u, 33u, 40u, reg::block_size + reg::block_record})
            untouched(TLM_READ_COMMAND, reg::result_block, length, 0, {}, tlm::TLM_BURST_ERROR_RESPONSE);
        for (unsigned int width : {4u, 32u, 63u})
            untouched(TLM_READ_COMMAND, reg::result_block, 64, width, {}, tlm::TLM_BURST_ERROR_RESPONSE);
        Access empty{TLM_READ_COMMAND, reg::result_block, 0, 0, 0};
        EXPECT_EQ(p.transact(empty), tlm::TLM_BURST_ERROR_RESPONSE) << p.target_name << " length 0";
        // A disabled byte anywhere in the burst, also in a repeating pattern.
        std::vector<unsigned char> late(64, TLM_BYTE_ENABLED);
        late[40] = TLM_BYTE_DISABLED;
        untouched(TLM_READ_COMMAND, reg::result_block, 64, 0, late, tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE);
        untouched(TLM_READ_COMMAND, reg::result_block, 64, 0, {TLM_BYTE_ENABLED, TLM_BYTE_DISABLED},
                  tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE);
        untouched(tlm::TLM_IGNORE_COMMAND, reg::result_block, 32, 0, {}, tlm::TLM_OK_RESPONSE);
        EXPECT_EQ(p.read(reg::status), 6u << bits::fifo_level_shift | bits::fifo_not_empty) << p.target_name;

        // More records than the FIFO holds: an underflow, nothing popped, nothing written.
        untouched(TLM_READ_COMMAND, reg::result_block, 7 * reg::block_record, 0, {}, tlm::TLM_GENERIC_ERROR_RESPONSE);
        EXPECT_EQ(p.read(reg::status), 6u << bits::fifo_level_shift | bits::fifo_not_empty | bits::fifo_underflow)
            << p.target_name;
        expect_entries(burst(p, 6), reference(line), 0, p.target_name);  // all six still there
        p.write(reg::control, control::reset);
    });
}

TEST(Block, BurstPopsTheOldestNormalsAsTheWordRegistersShowThem) {
    const ref::LineSetup line = line_of(20);  // 18 normals
    const auto expected = reference(line);
    test::run_on_both(corrected(), [&](Probe& p) {
        run_to_done(p, line);
        // A debugger sees the whole FIFO through the window, and stops at its level.
        std::vector<unsigned char> all(reg::block_size, canary);
        EXPECT_EQ(p.debug(TLM_READ_COMMAND, reg::result_block, all.data(), reg::block_size), 18 * reg::block_record);
        expect_entries(decode(all, 18 * reg::block_record), expected, 0, p.target_name + " debug");
        EXPECT_EQ(all[18 * reg::block_record], canary) << p.target_name;
        EXPECT_EQ(p.debug(TLM_READ_COMMAND, reg::result_block + 17 * reg::block_record + 24, all.data(), 16), 8u);
        EXPECT_EQ(all[0] | all[1] << 8, expected[17].t) << p.target_name;
        unsigned char word[4] = {};
        EXPECT_EQ(p.debug(tlm::TLM_WRITE_COMMAND, reg::result_block, word, 4), 0u) << p.target_name;
        EXPECT_EQ(level(p), 18u) << p.target_name;

        // All byte enables set (a one-byte pattern) and a streaming width above the length are a burst.
        std::vector<unsigned char> three(3 * reg::block_record, canary);
        EXPECT_EQ(p.burst(TLM_READ_COMMAND, reg::result_block, three, reg::block_size, {TLM_BYTE_ENABLED}),
                  tlm::TLM_OK_RESPONSE);
        expect_entries(decode(three, three.size()), expected, 0, p.target_name);
        // The word registers now show the fourth normal at the head.
        EXPECT_EQ(p.read(reg::result_index), static_cast<std::uint32_t>(expected[3].t)) << p.target_name;
        for (int i = 0; i < 3; ++i) {
            const std::uint64_t lo = p.read(reg::lo(reg::result_base, i)),
                                hi = p.read(reg::lo(reg::result_base, i) + 4);
            EXPECT_EQ(static_cast<ref::code_t>(lo | hi << 32), expected[3].code[i]) << p.target_name;
        }
        expect_entries(burst(p, 15), expected, 3, p.target_name);
        EXPECT_EQ(p.read(reg::status), 0u) << p.target_name;  // empty, and no underflow
        burst(p, 1, tlm::TLM_GENERIC_ERROR_RESPONSE);
        EXPECT_NE(p.read(reg::status) & bits::fifo_underflow, 0u) << p.target_name;
        p.write(reg::control, control::reset);
    });
}

TEST(Block, ABurstSeesOnlyTheNormalsStrobedBeforeItsTime) {
    const DeviceConfig c = corrected();
    const ref::LineSetup line = line_of(40);  // 38 normals
    const auto expected = reference(line);
    test::run_on_both(c, [&](Probe& p) {
        p.write_line(line);
        const sc_time start = sc_core::sc_time_stamp();
        p.write(reg::control, control::start);
        const tlm_model::LineTimes times =
            tlm_model::line_times(start, {}, c.variant.start_edge, tlm_model::ClockTimeline(period), 38);
        sc_core::wait(times.strobe(5) - sc_core::sc_time_stamp());  // exactly on the sixth strobe: not yet seen
        EXPECT_EQ(level(p), 5u) << p.target_name;
        burst(p, 6, tlm::TLM_GENERIC_ERROR_RESPONSE);
        expect_entries(burst(p, 5), expected, 0, p.target_name);
        sc_core::wait(times.strobe(9) + sc_time(1, sc_core::SC_PS) - sc_core::sc_time_stamp());
        expect_entries(burst(p, 5), expected, 5, p.target_name);
        EXPECT_EQ(level(p), 0u) << p.target_name;
        EXPECT_EQ(p.read(reg::done), 38u) << p.target_name;
        EXPECT_EQ(sc_core::sc_time_stamp(), times.busy_fall) << p.target_name;
        expect_entries(burst(p, 28), expected, 10, p.target_name);
        p.write(reg::control, control::reset);
    });
}

TEST(Block, OneBurstCarriesAtMostTheWindow) {
    const ref::LineSetup line = line_of(300);  // 298 normals: 128 + 128 + 42
    const auto expected = reference(line);
    test::run_on_both(corrected(), [&](Probe& p) {
        run_to_done(p, line);
        burst(p, reg::block_size / reg::block_record + 1, tlm::TLM_BURST_ERROR_RESPONSE);
        expect_entries(burst(p, 128), expected, 0, p.target_name);
        expect_entries(burst(p, 128), expected, 128, p.target_name);
        expect_entries(burst(p, 42), expected, 256, p.target_name);
        EXPECT_EQ(p.read(reg::status), 0u) << p.target_name;
    });
}
