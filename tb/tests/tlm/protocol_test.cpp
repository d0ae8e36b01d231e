// Base-protocol correctness of the register front end, on the TLM model and on the pin
// transactor alike: every error response, and that a refused access changes nothing.
#include <gtest/gtest.h>

#include "tests/tlm/probe.hpp"

using namespace normgen;
using test::Access;
using test::Probe;
using tlm::TLM_READ_COMMAND;
using tlm::TLM_WRITE_COMMAND;
namespace reg = tlm_model::reg;
namespace bits = tlm_model::status_bits;

namespace {
DeviceConfig corrected() { return DeviceConfig::preset("corrected"); }

tlm::tlm_response_status access(Probe& p, tlm::tlm_command command, sc_dt::uint64 address, std::uint32_t value = 0) {
    Access a{command, address, value};
    return p.transact(a);
}
}  // namespace

TEST(Protocol, AddressErrorOutsideTheMapOrUnaligned) {
    test::run_on_both(corrected(), [](Probe& p) {
        ASSERT_EQ(p.write(reg::count, 5), tlm::TLM_OK_RESPONSE);
        // Past the map, the reserved word after the registers, inside the RESULT_BLOCK window but not
        // at its start (its own errors are in block_test.cpp), far away, unaligned.
        for (sc_dt::uint64 a : {sc_dt::uint64{reg::size}, sc_dt::uint64{reg::registers_end},
                                sc_dt::uint64{reg::result_block + 4}, sc_dt::uint64{0x1000}, sc_dt::uint64{1} << 40,
                                sc_dt::uint64{reg::count + 2}, sc_dt::uint64{reg::count + 1}}) {
            EXPECT_EQ(access(p, TLM_READ_COMMAND, a), tlm::TLM_ADDRESS_ERROR_RESPONSE) << p.target_name << " " << a;
            EXPECT_EQ(access(p, TLM_WRITE_COMMAND, a, 9), tlm::TLM_ADDRESS_ERROR_RESPONSE) << p.target_name << " " << a;
        }
        EXPECT_EQ(p.read(reg::count), 5u) << p.target_name;
    });
}

TEST(Protocol, BurstErrorForAnyLengthButOneWordAndForStreaming) {
    test::run_on_both(corrected(), [](Probe& p) {
        ASSERT_EQ(p.write(reg::count, 5), tlm::TLM_OK_RESPONSE);
        for (unsigned int length : {0u, 1u, 2u, 8u, 16u}) {
            Access r{TLM_READ_COMMAND, reg::n0_base, 0, length, length};
            EXPECT_EQ(p.transact(r), tlm::TLM_BURST_ERROR_RESPONSE) << p.target_name << " length " << length;
            Access w{TLM_WRITE_COMMAND, reg::count, 7, length, length};
            EXPECT_EQ(p.transact(w), tlm::TLM_BURST_ERROR_RESPONSE) << p.target_name << " length " << length;
        }
        for (unsigned int width : {0u, 1u, 2u}) {
            Access w{TLM_WRITE_COMMAND, reg::count, 7, 4, width};
            EXPECT_EQ(p.transact(w), tlm::TLM_BURST_ERROR_RESPONSE) << p.target_name << " streaming width " << width;
        }
        Access wide{TLM_WRITE_COMMAND, reg::count, 6, 4, 8};  // streaming width above the length: no streaming
        EXPECT_EQ(p.transact(wide), tlm::TLM_OK_RESPONSE) << p.target_name;
        EXPECT_EQ(p.read(reg::count), 6u) << p.target_name;
    });
}

TEST(Protocol, ByteEnableErrorUnlessAllFourBytesAreEnabled) {
    test::run_on_both(corrected(), [](Probe& p) {
        ASSERT_EQ(p.write(reg::count, 5), tlm::TLM_OK_RESPONSE);
        const std::vector<std::vector<unsigned char>> partial = {
            {0xFF, 0x00, 0xFF, 0xFF}, {0x00}, {0xFF, 0x00}, {0x0F, 0xFF, 0xFF, 0xFF}};
        for (const auto& be : partial) {
            Access w{TLM_WRITE_COMMAND, reg::count, 9, 4, 4, be};
            EXPECT_EQ(p.transact(w), tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE) << p.target_name;
            Access r{TLM_READ_COMMAND, reg::count, 0, 4, 4, be};
            EXPECT_EQ(p.transact(r), tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE) << p.target_name;
        }
        EXPECT_EQ(p.read(reg::count), 5u) << p.target_name;
        Access all{TLM_WRITE_COMMAND, reg::count, 3, 4, 4, {0xFF}};  // a 1-byte pattern repeats over the word
        EXPECT_EQ(p.transact(all), tlm::TLM_OK_RESPONSE) << p.target_name;
        EXPECT_EQ(p.read(reg::count), 3u) << p.target_name;
    });
}

TEST(Protocol, CommandErrorForWritesToReadOnlyAndReadsOfWriteOnly) {
    test::run_on_both(corrected(), [](Probe& p) {
        const std::uint32_t read_only[] = {
            reg::id,   reg::config_widths, reg::config_variant, reg::fifo_depth,       reg::status,      reg::strobes,
            reg::done, reg::wait_result,   reg::result_base,    reg::result_base + 20, reg::result_index};
        const std::uint32_t status_before = p.read(reg::status);
        for (std::uint32_t a : read_only)
            EXPECT_EQ(access(p, TLM_WRITE_COMMAND, a, 0xFFFFFFFF), tlm::TLM_COMMAND_ERROR_RESPONSE)
                << p.target_name << " " << a;
        EXPECT_EQ(access(p, TLM_READ_COMMAND, reg::control), tlm::TLM_COMMAND_ERROR_RESPONSE) << p.target_name;
        EXPECT_EQ(p.read(reg::id), tlm_model::id_value) << p.target_name;
        EXPECT_EQ(p.read(reg::status), status_before) << p.target_name;
    });
}

TEST(Protocol, IgnoreCommandIsAcceptedAndDoesNothing) {
    test::run_on_both(corrected(), [](Probe& p) {
        ASSERT_EQ(p.write(reg::count, 5), tlm::TLM_OK_RESPONSE);
        EXPECT_EQ(access(p, tlm::TLM_IGNORE_COMMAND, reg::count, 9), tlm::TLM_OK_RESPONSE) << p.target_name;
        EXPECT_EQ(access(p, tlm::TLM_IGNORE_COMMAND, reg::control, tlm_model::control_bits::start),
                  tlm::TLM_OK_RESPONSE);
        EXPECT_EQ(p.read(reg::count), 5u) << p.target_name;
        EXPECT_EQ(p.read(reg::status) & bits::line_active, 0u) << p.target_name;
        EXPECT_EQ(access(p, tlm::TLM_IGNORE_COMMAND, 0x1000), tlm::TLM_ADDRESS_ERROR_RESPONSE) << p.target_name;
    });
}

TEST(Protocol, GenericErrorForAMissingDataPointer) {
    test::run_on_both(corrected(), [](Probe& p) {
        Access a{TLM_WRITE_COMMAND, reg::count, 1};
        a.null_data = true;
        EXPECT_EQ(p.transact(a), tlm::TLM_GENERIC_ERROR_RESPONSE) << p.target_name;
    });
}

TEST(Protocol, GenericErrorWhenTheTlmModelCannotRunTheLiteralControlUnit) {
    // The patent preset grounds the S inputs of 39/41 (OP3): the TLM model says so instead of
    // imitating it; the transactor shows what the pin-level device does (35 stuck at 1).
    const DeviceConfig patent = DeviceConfig::preset("patent");
    test::run_on_both(patent, [](Probe& p) {
        const bool model = p.target_name == "TLM model";
        sc_core::wait(sc_core::sc_time(1, sc_core::SC_NS));  // past power-up: the set flip-flops drive 35
        EXPECT_NE(p.read(reg::status) & bits::config_error, 0u) << p.target_name;
        p.write_line(ref::setup_line({0, 0, 1}, {1, 0, 0}, 8, DeviceConfig::preset("patent")));
        const auto start = p.write(reg::control, tlm_model::control_bits::start);
        const std::uint32_t status = p.read(reg::status);
        if (model) {
            EXPECT_EQ(start, tlm::TLM_GENERIC_ERROR_RESPONSE);
            EXPECT_EQ(status & (bits::line_active | bits::busy), 0u);
        } else {
            EXPECT_EQ(start, tlm::TLM_OK_RESPONSE);
            EXPECT_NE(status & bits::busy, 0u);           // 35 held at 1 by the grounded S inputs
            EXPECT_NE(status & bits::start_refused, 0u);  // so the loads never happen
        }
    });
}

TEST(Protocol, DebugTransportReadsWithoutSideEffectsAndWritesOnlyInputs) {
    test::run_on_both(corrected(), [](Probe& p) {
        unsigned char all[reg::size] = {};
        EXPECT_EQ(p.debug(TLM_READ_COMMAND, reg::id, all, reg::size), reg::control)
            << p.target_name;  // stops at CONTROL
        EXPECT_EQ(all[0] | all[1] << 8 | all[2] << 16, int(tlm_model::id_value)) << p.target_name;
        const unsigned int registers = reg::registers_end - reg::status;
        EXPECT_EQ(p.debug(TLM_READ_COMMAND, reg::status, all, reg::size - reg::status), registers);  // stops at 0x7C
        EXPECT_EQ(p.debug(TLM_READ_COMMAND, reg::registers_end, all, 4), 0u) << p.target_name;
        EXPECT_EQ(p.debug(TLM_READ_COMMAND, reg::result_block, all, 32), 0u) << p.target_name;  // the FIFO is empty
        EXPECT_EQ(p.debug(TLM_READ_COMMAND, reg::size, all, 4), 0u) << p.target_name;
        EXPECT_EQ(p.debug(TLM_READ_COMMAND, reg::count + 1, all, 4), 0u) << p.target_name;
        p.debug_read(reg::result_base);  // an empty FIFO: no underflow for a debugger's look
        EXPECT_EQ(p.debug_read(reg::status) & bits::fifo_underflow, 0u) << p.target_name;
        unsigned char word[4] = {7, 0, 0, 0};
        EXPECT_EQ(p.debug(TLM_WRITE_COMMAND, reg::count, word, 4), 4u) << p.target_name;
        EXPECT_EQ(p.read(reg::count), 7u) << p.target_name;
        unsigned char start[4] = {tlm_model::control_bits::start, 0, 0, 0};
        EXPECT_EQ(p.debug(TLM_WRITE_COMMAND, reg::control, start, 4), 0u) << p.target_name;
        EXPECT_EQ(p.debug(TLM_WRITE_COMMAND, reg::status, start, 4), 0u) << p.target_name;
        EXPECT_EQ(p.read(reg::status) & bits::line_active, 0u) << p.target_name;
        p.read(reg::result_base);  // a real read of an empty FIFO does underflow
        EXPECT_NE(p.debug_read(reg::status) & bits::fifo_underflow, 0u) << p.target_name;
    });
}

TEST(Registers, WideCodesAreLoHiPairsSignExtendedAndCutToTheirWidth) {
    DeviceConfig c = corrected();
    c.arith.width = 48;
    c.arith.cos_width = 40;
    c.counter_width = 12;
    test::run_on_both(c, [](Probe& p) {
        EXPECT_EQ(p.read(reg::config_widths), 48u | 40u << 8 | 12u << 16) << p.target_name;
        EXPECT_EQ(p.read(reg::fifo_depth), 1u << 12) << p.target_name;
        p.write(reg::lo(reg::n0_base, 1), 0x89ABCDEF);
        p.write(reg::lo(reg::n0_base, 1) + 4, 0x12348123);  // bits above 47 are not in the register
        EXPECT_EQ(p.read(reg::lo(reg::n0_base, 1)), 0x89ABCDEFu) << p.target_name;
        EXPECT_EQ(p.read(reg::lo(reg::n0_base, 1) + 4), 0xFFFF8123u) << p.target_name;  // bit 47 set: negative
        p.write(reg::cos_hi, 0xFFFFFFFF);
        EXPECT_EQ(p.read(reg::cos_hi), 0xFFu) << p.target_name;  // 40-bit unsigned
        p.write(reg::count, 0x12345);
        EXPECT_EQ(p.read(reg::count), 0x345u) << p.target_name;  // 12-bit counter 14
    });
}
