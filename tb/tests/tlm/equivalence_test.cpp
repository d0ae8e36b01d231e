// The TLM model against the pin-level model behind the transactor: the same seeded random lines
// through the same TLM test sequence in one elaboration; every normal bit-exact, every 34 strobe
// time, 35's fall and STATUS equal to the picosecond. Lines back to back, with idle gaps of every
// phase, and some reset mid-line. Also checked against the reference arithmetic directly, so that
// a fault common to both models fails too. The block read path (DONE, then RESULT_BLOCK bursts)
// is checked the same way across the targets and against the word path.
#include <gtest/gtest.h>

#include <algorithm>

#include <normgen/tlm/line_timing.hpp>
#include "tlm/outcome_compare.hpp"
#include "tlm/random_tlm_lines.hpp"
#include <normgen/ref/reference_line.hpp>
#include <normgen/tlm/register_map.hpp>
#include "tlm/tlm_bench.hpp"

using namespace normgen;
using sc_core::SC_NS;
using sc_core::SC_PS;
using sc_core::sc_time;

namespace {
DeviceConfig config_of(const char* preset, int width, int cos_width, ref::Rounding rounding) {
    DeviceConfig c = DeviceConfig::preset(preset);
    c.arith.width = width;
    c.arith.cos_width = cos_width;
    c.arith.rounding = rounding;
    return c;
}

// Each line's normals are the reference's N(2), N(3), ... and it strobed counter + 1 of them.
void expect_reference_normals(const DeviceConfig& config, const std::vector<tb::TlmLine>& lines,
                              const std::vector<tb::TlmLineOutcome>& outcomes) {
    ASSERT_EQ(outcomes.size(), lines.size());
    for (std::size_t l = 0; l < lines.size(); ++l) {
        if (lines[l].reset_after) continue;
        const auto expected = ref::reference_line(lines[l].setup, config.arith, lines[l].setup.counter + 1);
        ASSERT_EQ(outcomes[l].normals.size(), expected.size()) << "line " << l;
        EXPECT_EQ(outcomes[l].strobes, expected.size()) << "line " << l;
        for (std::size_t k = 0; k < expected.size(); ++k) {
            EXPECT_EQ(outcomes[l].normals[k].entry.t, expected[k].t);
            EXPECT_EQ(outcomes[l].normals[k].entry.code, expected[k].code) << "line " << l << " normal " << k;
        }
    }
}

// `count` seeded random lines, added to `bench`.
std::vector<tb::TlmLine> add_random_lines(tb::TlmBench& bench, const DeviceConfig& config, sc_time period,
                                          unsigned long long seed, long long count) {
    tb::RandomLineOptions random;
    random.seed = seed;
    random.count = count;
    auto lines = tb::random_tlm_lines(config, random, period);
    for (const auto& l : lines) bench.add_line(l);
    return lines;
}

void expect_equivalent(const DeviceConfig& config, sc_time period, unsigned long long seed, long long count,
                       std::optional<sc_time> quantum = std::nullopt) {
    tb::TlmBenchOptions options;
    options.config = config;
    options.clock_period = period;
    options.quantum = quantum;
    tb::TlmBench bench("bench", options, {tb::TlmTarget::tlm_model, tb::TlmTarget::pin_transactor});
    const auto lines = add_random_lines(bench, config, period, seed, count);
    ASSERT_TRUE(bench.run());
    const auto& model = bench.initiator(0).outcomes();
    const auto& pin = bench.initiator(1).outcomes();
    const tb::OutcomeComparison c = tb::compare_outcomes(model, pin);
    for (const auto& s : c.shown) ADD_FAILURE() << s;
    EXPECT_EQ(c.differences, 0);
    EXPECT_EQ(c.lines, count);
    EXPECT_EQ(bench.initiator(0).bus_errors(), 0);
    EXPECT_EQ(bench.initiator(1).bus_errors(), 0);
    expect_reference_normals(config, lines, model);
    long long resets = 0;
    for (const auto& l : lines) resets += l.reset_after.has_value();
    EXPECT_GT(resets, 0);  // the mix really contains mid-line resets
    EXPECT_LT(resets, count);
}
void expect_no_difference(const tb::OutcomeComparison& c, long long lines, const char* what) {
    for (const auto& s : c.shown) ADD_FAILURE() << what << ": " << s;
    EXPECT_EQ(c.differences, 0) << what;
    EXPECT_EQ(c.lines, lines) << what;
}

// Both targets, each on the word and on the block path, in one elaboration.
void expect_block_path_equivalent(const DeviceConfig& config, sc_time period, unsigned long long seed, long long count,
                                  std::uint64_t fifo_depth, std::optional<sc_time> quantum = std::nullopt) {
    tb::TlmBenchOptions options;
    options.config = config;
    options.clock_period = period;
    options.fifo_depth = fifo_depth;
    options.quantum = quantum;
    using tb::ReadPath;
    using tb::TlmTarget;
    tb::TlmBench bench("bench", options,
                       {{TlmTarget::tlm_model, ReadPath::word},
                        {TlmTarget::pin_transactor, ReadPath::word},
                        {TlmTarget::tlm_model, ReadPath::block},
                        {TlmTarget::pin_transactor, ReadPath::block}});
    const auto lines = add_random_lines(bench, config, period, seed, count);
    ASSERT_TRUE(bench.run());
    for (std::size_t i = 0; i < bench.targets(); ++i) EXPECT_EQ(bench.initiator(i).bus_errors(), 0) << i;
    const auto &model_word = bench.initiator(0).outcomes(), &pin_word = bench.initiator(1).outcomes();
    const auto &model_block = bench.initiator(2).outcomes(), &pin_block = bench.initiator(3).outcomes();
    // Across the targets on the block path: everything, to the picosecond.
    expect_no_difference(tb::compare_outcomes(model_block, pin_block), count, "block path, model vs transactor");
    // Against the word path: the same normals, START, 35 fall, strobes and STATUS; only the time
    // each normal was read differs.
    expect_no_difference(tb::compare_outcomes(model_word, model_block, 10, false), count, "TLM model, word vs block");
    expect_no_difference(tb::compare_outcomes(pin_word, pin_block, 10, false), count, "transactor, word vs block");
    expect_reference_normals(config, lines, model_block);
    // Lines the FIFO holds took the block path (their normals were read when 35 fell); longer ones
    // were read by words.
    const std::uint64_t depth = fifo_depth ? fifo_depth : std::uint64_t{1} << config.counter_width;
    long long block_lines = 0, word_lines = 0;
    for (std::size_t l = 0; l < lines.size(); ++l) {
        if (lines[l].reset_after) continue;
        const long long strobes =
            tlm_model::strobes_for_count(static_cast<std::uint32_t>(lines[l].setup.counter), config.counter_width);
        const bool block = strobes <= static_cast<long long>(depth);
        ++(block ? block_lines : word_lines);
        const tb::TlmLineOutcome& out = model_block[l];
        const bool read_at_fall = std::all_of(out.normals.begin(), out.normals.end(),
                                              [&](const tb::TlmNormal& n) { return n.time == out.done_time; });
        EXPECT_EQ(read_at_fall, block) << "line " << l << " strobes " << strobes;
    }
    EXPECT_GT(block_lines, 0);
    if (fifo_depth) {
        EXPECT_GT(word_lines, 0);
    }
}
}  // namespace

namespace {
DeviceConfig literal_n2(DeviceConfig c) {  // carry-in 0, counter 14 loaded with n-2
    c.arith.carry_in = 0;
    c.variant.counter_load = CounterLoad::n_minus_2;
    return c;
}

DeviceConfig falling_start(DeviceConfig c) {
    c.variant.start_edge = StartEdge::leading_falling;
    return c;
}

// One word-path equivalence run: the device, clock period and quantum (0: none) in ps, the seed
// and the number of lines.
struct EquivalenceRun {
    const char* name;
    DeviceConfig config;
    long long period_ps;
    unsigned long long seed;
    long long count;
    long long quantum_ps = 0;
};

class Equivalence : public ::testing::TestWithParam<EquivalenceRun> {};

std::string name_of(const ::testing::TestParamInfo<EquivalenceRun>& info) { return info.param.name; }
void PrintTo(const EquivalenceRun& r, std::ostream* os) { *os << r.name; }  // not the bytes, in ctest -N
}  // namespace

TEST_P(Equivalence, SameNormalsTimesAndStatus) {
    const EquivalenceRun& r = GetParam();
    std::optional<sc_time> quantum;
    if (r.quantum_ps > 0) quantum = sc_time(static_cast<double>(r.quantum_ps), SC_PS);
    expect_equivalent(r.config, sc_time(static_cast<double>(r.period_ps), SC_PS), r.seed, r.count, quantum);
}

// >= 1,000 lines in the default run. 37.501 ns: the half period rounds (18.751 ns), so the
// clock's edges are not at k * P / 2. FastClock: faster than the bus pulses, short lines end
// before START has returned. Decoupled: the TLM model's initiator runs up to 1 us ahead; its view
// and times must not change.
INSTANTIATE_TEST_SUITE_P(
    Corrected, Equivalence,
    ::testing::Values(
        EquivalenceRun{"W16C16Truncate", config_of("corrected", 16, 16, ref::Rounding::truncate), 100000, 1, 250},
        EquivalenceRun{"W24C20NearestOddPicosecondPeriod", config_of("corrected", 24, 20, ref::Rounding::nearest),
                       37501, 2, 250},
        EquivalenceRun{"LiteralArithmeticCarryIn0CounterN2",
                       literal_n2(config_of("corrected", 12, 10, ref::Rounding::truncate)), 50000, 3, 250},
        EquivalenceRun{"FallingStartEdgeWidest", falling_start(config_of("corrected", 48, 48, ref::Rounding::nearest)),
                       7300, 4, 150},
        EquivalenceRun{"NarrowestFormatsFastClock", config_of("corrected", 6, 6, ref::Rounding::truncate), 3000, 5,
                       100},
        EquivalenceRun{"TemporalDecouplingKeepsEveryTime", config_of("corrected", 16, 16, ref::Rounding::truncate),
                       100000, 6, 100, 1000000}),
    name_of);

// >= 100,000 lines, label "regression".
INSTANTIATE_TEST_SUITE_P(
    Regression, Equivalence,
    ::testing::Values(
        EquivalenceRun{"CorrectedManyLines", config_of("corrected", 18, 22, ref::Rounding::nearest), 100000, 11, 40000},
        EquivalenceRun{"LiteralArithmeticManyLines",
                       literal_n2(config_of("corrected", 20, 16, ref::Rounding::truncate)), 33333, 12, 40000},
        EquivalenceRun{"FallingEdgeDecoupledManyLines",
                       falling_start(config_of("corrected", 32, 32, ref::Rounding::truncate)), 10001, 13, 20000,
                       500000}),
    name_of);

namespace {
// One block-path run: as EquivalenceRun, with the FIFO depth (0: the default, every line fits).
struct BlockRun {
    const char* name;
    DeviceConfig config;
    long long period_ps;
    unsigned long long seed;
    long long count;
    std::uint64_t fifo_depth;
    long long quantum_ps = 0;
};

class EquivalenceBlock : public ::testing::TestWithParam<BlockRun> {};

std::string block_name_of(const ::testing::TestParamInfo<BlockRun>& info) { return info.param.name; }
void PrintTo(const BlockRun& r, std::ostream* os) { *os << r.name; }
}  // namespace

TEST_P(EquivalenceBlock, BothTargetsOnBothReadPaths) {
    const BlockRun& r = GetParam();
    std::optional<sc_time> quantum;
    if (r.quantum_ps > 0) quantum = sc_time(static_cast<double>(r.quantum_ps), SC_PS);
    expect_block_path_equivalent(r.config, sc_time(static_cast<double>(r.period_ps), SC_PS), r.seed, r.count,
                                 r.fifo_depth, quantum);
}

// WholeLines: the default FIFO holds every line; lines above 128 normals take several bursts.
// LongerThanTheFifo: lines the 100-deep FIFO cannot hold are read by words.
INSTANTIATE_TEST_SUITE_P(
    Corrected, EquivalenceBlock,
    ::testing::Values(BlockRun{"WholeLinesInOneOrMoreBursts", config_of("corrected", 24, 20, ref::Rounding::nearest),
                               37501, 7, 150, 0},
                      BlockRun{"LinesLongerThanTheFifoFallBackToWords",
                               falling_start(config_of("corrected", 48, 48, ref::Rounding::truncate)), 50000, 8, 150,
                               100},
                      BlockRun{"TemporalDecouplingAndAFastClock", config_of("corrected", 6, 6, ref::Rounding::truncate),
                               3000, 9, 100, 0, 1000000}),
    block_name_of);

// >= 100,000 lines, label "regression".
INSTANTIATE_TEST_SUITE_P(Regression, EquivalenceBlock,
                         ::testing::Values(BlockRun{"ManyLinesBothPathsBothTargets",
                                                    literal_n2(config_of("corrected", 20, 16, ref::Rounding::truncate)),
                                                    33333, 14, 10000, 300, 500000}),
                         block_name_of);

TEST(OutcomeComparison, FindsADifferentCodeTimeOrStatus) {
    tb::TlmLineOutcome line;
    line.normals.push_back({{{1, 2, 3}, 2}, sc_time(150, SC_NS)});
    line.done_time = sc_time(200, SC_NS);
    const std::vector<tb::TlmLineOutcome> same{line};
    EXPECT_EQ(tb::compare_outcomes(same, same).differences, 0);
    auto code = same, time = same, status = same, missing = same;
    code[0].normals[0].entry.code[1] = 4;
    time[0].normals[0].time += sc_time(1, SC_PS);
    status[0].status = tlm_model::status_bits::fifo_overflow;
    missing[0].normals.clear();
    for (const auto& other : {code, time, status, missing}) {
        const tb::OutcomeComparison c = tb::compare_outcomes(same, other);
        EXPECT_EQ(c.differences, 1);
        EXPECT_EQ(c.shown.size(), 1u);
    }
    EXPECT_EQ(tb::compare_outcomes(same, time, 10, false).differences, 0);  // the read time alone is ignored
    EXPECT_EQ(tb::compare_outcomes(same, code, 10, false).differences, 1);
}

// stream_normals (sim_bench's path): every normal of every line reaches the sink, in order, with
// its read time, on both read paths, and none is stored; the outcomes are otherwise the same.
TEST(TlmStreaming, TheSinkGetsTheNormalsTheOutcomesWouldHold) {
    const DeviceConfig c = DeviceConfig::preset("corrected");
    const sc_time period(100, SC_NS);
    tb::TlmBenchOptions options;
    options.config = c;
    options.clock_period = period;
    options.fifo_depth = 100;  // lines longer than that are read by words on the block path
    using tb::ReadPath;
    using tb::TlmTarget;
    tb::TlmBench bench("bench", options,
                       {{TlmTarget::tlm_model, ReadPath::block},
                        {TlmTarget::tlm_model, ReadPath::block},
                        {TlmTarget::tlm_model, ReadPath::word},
                        {TlmTarget::tlm_model, ReadPath::word}});
    add_random_lines(bench, c, period, 21, 40);
    std::vector<tb::TlmNormal> streamed[2];
    for (int k = 0; k < 2; ++k)
        bench.initiator(2 * k + 1).stream_normals([&streamed, k](const tb::TlmNormal* normals, std::size_t count) {
            streamed[k].insert(streamed[k].end(), normals, normals + count);
        });
    ASSERT_TRUE(bench.run());
    for (int k = 0; k < 2; ++k) {
        std::vector<tb::TlmNormal> stored;
        for (const auto& line : bench.initiator(2 * k).outcomes())
            stored.insert(stored.end(), line.normals.begin(), line.normals.end());
        ASSERT_GT(stored.size(), 1000u);
        ASSERT_EQ(streamed[k].size(), stored.size()) << k;
        for (std::size_t i = 0; i < stored.size(); ++i) {
            EXPECT_EQ(streamed[k][i].entry.t, stored[i].entry.t) << k << ' ' << i;
            EXPECT_EQ(streamed[k][i].entry.code, stored[i].entry.code) << k << ' ' << i;
            EXPECT_EQ(streamed[k][i].time, stored[i].time) << k << ' ' << i;
        }
        const auto &kept = bench.initiator(2 * k).outcomes(), &streaming = bench.initiator(2 * k + 1).outcomes();
        ASSERT_EQ(streaming.size(), kept.size());
        for (std::size_t l = 0; l < kept.size(); ++l) {
            EXPECT_TRUE(streaming[l].normals.empty());
            EXPECT_EQ(streaming[l].strobes, kept[l].strobes) << l;
            EXPECT_EQ(streaming[l].status, kept[l].status) << l;
            EXPECT_EQ(streaming[l].done_time, kept[l].done_time) << l;
        }
    }
}
