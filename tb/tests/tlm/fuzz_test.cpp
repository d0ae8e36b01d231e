// Seeded randomised base-protocol traffic against the register targets (docs/robustness.md):
// random addresses (mapped, unaligned, past the map, anywhere in 64 bits), commands (read, write,
// ignore), data lengths (0 .. 16, huge), streaming widths, byte-enable patterns of any length,
// missing data pointers, debug transport, annotated delays, CONTROL writes (START, RESET, POP
// in any mix) and RESULT_BLOCK bursts at any moment of a line. Every response must be the one the
// register map (docs/tlm.md) defines for that payload, no byte outside the transferred data may change, the
// read-back of the input registers, the ID and configuration registers and the STATUS invariants
// must hold throughout, and afterwards a clean line must still give the reference normals.
#include <gtest/gtest.h>

#include "tests/tlm/fuzzer.hpp"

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
    for (const auto status :
         {tlm::TLM_OK_RESPONSE, tlm::TLM_GENERIC_ERROR_RESPONSE, tlm::TLM_ADDRESS_ERROR_RESPONSE,
          tlm::TLM_COMMAND_ERROR_RESPONSE, tlm::TLM_BURST_ERROR_RESPONSE, tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE})
        EXPECT_GT(t.by_status[index_of(status)], 0) << "response " << status << " never drawn";
    EXPECT_GT(t.starts, 0);
    EXPECT_GT(t.resets, 0);
    EXPECT_GT(t.bursts, 0);
    EXPECT_GT(t.burst_underflows, 0);
}
}  // namespace

TEST(TlmFuzz, TheLiteralControlUnitDeclinesEveryStart) {
    FuzzOptions o;
    o.config = DeviceConfig::preset("patent");
    o.transactions = 3000;
    o.seed = 3;
    const FuzzTally t = run_fuzzer(o);
    EXPECT_GT(t.generic_starts, 0);
    EXPECT_EQ(t.generic_starts, t.starts);
}

namespace {
// One fuzzing run on the corrected device: W, C and the counter width; the target, FIFO depth
// (0: the default), transactions and seed.
struct FuzzRun {
    const char* name;
    int width, cos_width, counter_width;
    bool pin_transactor;
    std::uint64_t fifo_depth;
    long long transactions;
    std::uint64_t seed;
};

class RandomTraffic : public ::testing::TestWithParam<FuzzRun> {};

std::string name_of(const ::testing::TestParamInfo<FuzzRun>& info) { return info.param.name; }
void PrintTo(const FuzzRun& r, std::ostream* os) { *os << r.name; }  // not the bytes, in ctest -N
}  // namespace

TEST_P(RandomTraffic, EveryResponseKindIsDrawnAndDefined) {
    const FuzzRun& r = GetParam();
    FuzzOptions o;
    o.config = config(r.width, r.cos_width, r.counter_width);
    o.pin_transactor = r.pin_transactor;
    o.fifo_depth = r.fifo_depth;
    o.transactions = r.transactions;
    o.seed = r.seed;
    expect_every_kind_exercised(run_fuzzer(o));
}

// SmallFifoAndWideCodes: 48-bit codes use both halves of every pair; a 4-deep FIFO overflows on
// most lines.
INSTANTIATE_TEST_SUITE_P(
    TlmFuzz, RandomTraffic,
    ::testing::Values(FuzzRun{"TenThousandRandomTransactionsOnTheTlmModel", 24, 24, 16, false, 0, 10000, 1},
                      FuzzRun{"SmallFifoAndWideCodesOnTheTlmModel", 48, 48, 8, false, 4, 10000, 2},
                      FuzzRun{"TenThousandRandomTransactionsOnThePinTransactor", 16, 16, 8, true, 0, 10000, 4}),
    name_of);

// Label "regression".
INSTANTIATE_TEST_SUITE_P(
    RegressionTlmFuzz, RandomTraffic,
    ::testing::Values(FuzzRun{"MillionRandomTransactionsOnTheTlmModel", 20, 22, 12, false, 64, 1000000, 20240601},
                      FuzzRun{"MillionRandomTransactionsOnThePinTransactor", 16, 16, 8, true, 0, 1000000, 5}),
    name_of);
