// Seeded randomised base-protocol traffic against the register targets (docs/robustness.md):
// random addresses (mapped, unaligned, past the map, anywhere in 64 bits), commands (read, write,
// ignore), data lengths (0 .. 16, huge), streaming widths, byte-enable patterns of any length,
// missing data pointers, debug transport, annotated delays, CONTROL writes (START, RESET, POP
// in any mix) and RESULT_BLOCK bursts at any moment of a line. Every response must be the one the
// register map (docs/tlm.md) defines for that payload, no byte outside the transferred data may change, the
// read-back of the input registers, the ID and configuration registers and the STATUS invariants
// must hold throughout, and afterwards a clean line must still give the reference normals.
#include <gtest/gtest.h>

#include "fuzzer.hpp"

using namespace normgen;
using namespace normgen::fuzz;

namespace {
DeviceConfig config(int width, int cos_width, int counter_width) {
    DeviceConfig c = DeviceConfig::preset("corrected");
    c.arith.width = width;
    c.arith.cos_width = cos_width;
    c.counter_width = counter_width;
    return c;
}

void expect_every_kind_exercised(const FuzzTally& t) {
    EXPECT_EQ(t.by_status[index_of(tlm::TLM_INCOMPLETE_RESPONSE)], 0) << "every access gets a response";
    for (const auto status : {tlm::TLM_OK_RESPONSE, tlm::TLM_GENERIC_ERROR_RESPONSE, tlm::TLM_ADDRESS_ERROR_RESPONSE,
                              tlm::TLM_COMMAND_ERROR_RESPONSE, tlm::TLM_BURST_ERROR_RESPONSE,
                              tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE})
        EXPECT_GT(t.by_status[index_of(status)], 0) << "response " << status << " never drawn";
    EXPECT_GT(t.starts, 0);
    EXPECT_GT(t.resets, 0);
    EXPECT_GT(t.bursts, 0);
    EXPECT_GT(t.burst_underflows, 0);
}
}  // namespace

TEST(TlmFuzz, TenThousandRandomTransactionsOnTheTlmModel) {
    FuzzOptions o;
    o.config = config(24, 24, 16);
    o.seed = 1;
    expect_every_kind_exercised(run_fuzzer(o));
}

TEST(TlmFuzz, SmallFifoAndWideCodesOnTheTlmModel) {
    // 48-bit codes use both halves of every pair; a 4-deep FIFO overflows on most lines.
    FuzzOptions o;
    o.config = config(48, 48, 8);
    o.fifo_depth = 4;
    o.seed = 2;
    expect_every_kind_exercised(run_fuzzer(o));
}

TEST(TlmFuzz, TheLiteralControlUnitDeclinesEveryStart) {
    FuzzOptions o;
    o.config = DeviceConfig::preset("patent");
    o.transactions = 3000;
    o.seed = 3;
    const FuzzTally t = run_fuzzer(o);
    EXPECT_GT(t.generic_starts, 0);
    EXPECT_EQ(t.generic_starts, t.starts);
}

TEST(TlmFuzz, TenThousandRandomTransactionsOnThePinTransactor) {
    FuzzOptions o;
    o.config = config(16, 16, 8);
    o.pin_transactor = true;
    o.seed = 4;
    expect_every_kind_exercised(run_fuzzer(o));
}

TEST(RegressionTlmFuzz, MillionRandomTransactionsOnTheTlmModel) {
    FuzzOptions o;
    o.config = config(20, 22, 12);
    o.fifo_depth = 64;
    o.transactions = 1000000;
    o.seed = 20240601;
    expect_every_kind_exercised(run_fuzzer(o));
}

TEST(RegressionTlmFuzz, MillionRandomTransactionsOnThePinTransactor) {
    FuzzOptions o;
    o.config = config(16, 16, 8);
    o.transactions = 1000000;
    o.pin_transactor = true;
    o.seed = 5;
    expect_every_kind_exercised(run_fuzzer(o));
}
