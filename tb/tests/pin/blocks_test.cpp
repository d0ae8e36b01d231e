// The leaf blocks of Fig. 1-4 on their own: each test elaborates one block between nets it drives
// itself (ctest runs each test in its own process: SystemC elaborates once per process).
#include <gtest/gtest.h>

#include <normgen/pin/adder.hpp>
#include <normgen/pin/d_flip_flop.hpp>
#include <normgen/pin/down_counter.hpp>
#include <normgen/pin/multiplexer.hpp>

using namespace normgen;
using namespace normgen::pin;

namespace {
const sc_core::sc_time zero = sc_core::SC_ZERO_TIME;

// Lets every delta cycle of the zero-delay blocks settle.
void settle() { sc_core::sc_start(1, sc_core::SC_NS); }

// Flip-flops 39 and 41: a 7474 half with active-low asynchronous set and reset.
struct FlipFlopBench {
    Wire d{"d"}, c{"c"}, s_n{"s_n"}, r_n{"r_n"}, q{"q"}, q_n{"q_n"};
    DFlipFlop ff;
    explicit FlipFlopBench(ClockEdge edge) : ff("dff", edge, zero) {
        ff.d(d), ff.c(c), ff.s_n(s_n), ff.r_n(r_n), ff.q(q), ff.q_n(q_n);
    }
    void clock(bool level) {
        c.write(level);
        settle();
    }
};

// Counter 14: cascaded 74193s counting down, K bits.
struct CounterBench {
    static constexpr int width = 4;
    Bus data{"data"};
    Wire load_n{"load_n"}, count_down{"count_down"}, borrow_n{"borrow_n"};
    DownCounter counter{"counter_14", width, zero};
    CounterBench() {
        counter.data(data), counter.load_n(load_n), counter.count_down(count_down), counter.borrow_n(borrow_n);
    }
    void load(bus_t value) {
        data.write(value);
        load_n.write(false);
        settle();
        load_n.write(true);
        settle();
    }
    void count_down_to(bool level) {
        count_down.write(level);
        settle();
    }
};
}  // namespace

TEST(FlipFlop, SetAndResetBothLowDriveQAndInvertedQHigh) {
    FlipFlopBench b(ClockEdge::rising);  // S = R = 0 from power-up
    settle();
    EXPECT_TRUE(b.q.read());
    EXPECT_TRUE(b.q_n.read());  // the 7474's forbidden state: both outputs high, not complements
    b.clock(true);              // a clock edge cannot override the asynchronous inputs
    EXPECT_TRUE(b.q.read() && b.q_n.read());
}

TEST(FlipFlop, SetAloneSetsResetAloneResets) {
    FlipFlopBench b(ClockEdge::rising);
    b.s_n.write(false), b.r_n.write(true);
    settle();
    EXPECT_TRUE(b.q.read());
    EXPECT_FALSE(b.q_n.read());
    b.s_n.write(true), b.r_n.write(false);
    settle();
    EXPECT_FALSE(b.q.read());
    EXPECT_TRUE(b.q_n.read());
}

class FlipFlopEdge : public ::testing::TestWithParam<ClockEdge> {};

TEST_P(FlipFlopEdge, CapturesDOnItsEdgeOnly) {
    const bool rising = GetParam() == ClockEdge::rising;
    FlipFlopBench b(GetParam());
    b.s_n.write(true), b.r_n.write(false);  // start from Q = 0
    b.c.write(!rising);                     // the edge to come is the opposite level
    settle();
    b.r_n.write(true);
    b.d.write(true);
    settle();
    b.clock(!rising);  // the level it already has: no edge, nothing captured
    EXPECT_FALSE(b.q.read());
    b.clock(rising);  // the active edge
    EXPECT_TRUE(b.q.read());
    EXPECT_FALSE(b.q_n.read());
    b.d.write(false);
    b.clock(!rising);  // the inactive edge keeps Q
    EXPECT_TRUE(b.q.read());
}

INSTANTIATE_TEST_SUITE_P(RisingAndFalling, FlipFlopEdge, ::testing::Values(ClockEdge::rising, ClockEdge::falling),
                         [](const auto& info) { return info.param == ClockEdge::rising ? "rising" : "falling"; });

TEST(Counter14, LoadIsAsynchronousAndLevelSensitive) {
    CounterBench b;
    b.count_down_to(true);  // no count edge from here on
    b.data.write(5);
    b.load_n.write(false);
    settle();
    EXPECT_EQ(b.counter.count(), 5u);  // loaded without any clock
    b.data.write(9);
    settle();
    EXPECT_EQ(b.counter.count(), 9u);  // follows pin 23 while pin 30 is low
    b.load_n.write(true);
    b.data.write(3);
    settle();
    EXPECT_EQ(b.counter.count(), 9u);  // holds once released
}

TEST(Counter14, CountsDownOnRisingEdgesOfNet36) {
    CounterBench b;
    b.count_down_to(true);
    b.load(3);
    for (std::uint64_t before = 3; before > 0; --before) {
        b.count_down_to(false);
        EXPECT_EQ(b.counter.count(), before) << "a falling edge does not count";
        b.count_down_to(true);
        EXPECT_EQ(b.counter.count(), before - 1);
    }
}

TEST(Counter14, BorrowIsLowWhileTheCountIsZeroAndNet36Low) {
    CounterBench b;
    b.count_down_to(true);
    b.load(1);
    b.count_down_to(false);
    EXPECT_TRUE(b.borrow_n.read());  // count 1
    b.count_down_to(true);
    EXPECT_EQ(b.counter.count(), 0u);
    EXPECT_TRUE(b.borrow_n.read());  // count 0 but 36 high
    b.count_down_to(false);
    EXPECT_FALSE(b.borrow_n.read());
    b.count_down_to(true);  // the next edge wraps to all ones, as the 74193 does
    EXPECT_EQ(b.counter.count(), (1u << CounterBench::width) - 1);
    EXPECT_TRUE(b.borrow_n.read());
}

class Multiplexer44 : public ::testing::TestWithParam<MuxSelect> {};

TEST_P(Multiplexer44, SelectZeroPassesTheInputItsPolarityNames) {
    Bus in_1{"in_1"}, in_2{"in_2"}, out{"out"};
    Wire select{"select"};
    Multiplexer mux("mux_44", GetParam(), zero);
    mux.in_1(in_1), mux.in_2(in_2), mux.select(select), mux.out(out);
    in_1.write(111), in_2.write(-222);
    settle();
    const bool zero_selects_in_1 = GetParam() == MuxSelect::working;  // OP5: the pins when 35 = 0
    EXPECT_EQ(out.read(), zero_selects_in_1 ? 111 : -222);
    select.write(true);
    settle();
    EXPECT_EQ(out.read(), zero_selects_in_1 ? -222 : 111);
    in_2.write(333), in_1.write(444);
    settle();
    EXPECT_EQ(out.read(), zero_selects_in_1 ? 333 : 444) << "the selected input is followed";
}

INSTANTIATE_TEST_SUITE_P(BothPolarities, Multiplexer44, ::testing::Values(MuxSelect::working, MuxSelect::text),
                         [](const auto& info) { return info.param == MuxSelect::working ? "working" : "text"; });

// Adders 1/5/9: A = ~N(t-1) from register 46's inverted output, B = the product, carry-in tied.
struct AdderBench {
    static constexpr int width = 8;
    Bus in_a{"in_a"}, in_b{"in_b"}, out{"out"};
    Wire carry_in{"carry_in"};
    Adder adder{"adder_1", width, zero};
    AdderBench() { adder.in_a(in_a), adder.in_b(in_b), adder.carry_in(carry_in), adder.out(out); }
    bus_t sum(bus_t a, bus_t b, bool carry) {
        in_a.write(a), in_b.write(b), carry_in.write(carry);
        settle();
        return out.read();
    }
};

class AdderCarry : public ::testing::TestWithParam<int> {};

TEST_P(AdderCarry, InvertedInputPlusCarrySubtracts) {
    const int carry = GetParam();
    AdderBench b;
    for (const auto& [prev, product] : {std::pair<bus_t, bus_t>{5, 9}, {-20, 33}, {40, -7}, {0, 0}})
        EXPECT_EQ(b.sum(~prev, product, carry), product - prev - 1 + carry)
            << "~N + P + cin = P - N - 1 + cin (carry-in " << carry << ", OP1)";
}

TEST_P(AdderCarry, WrapsAtTheWidth) {
    const int carry = GetParam();
    AdderBench b;
    const bus_t max = (bus_t{1} << (AdderBench::width - 1)) - 1;
    // max + 1 - carry + carry = max + 1, one past the top: the two's complement wrap to the bottom
    EXPECT_EQ(b.sum(max, 1 - carry, carry == 1), -max - 1);
    EXPECT_EQ(b.sum(-max - 1, -1, carry == 1), carry ? -max - 1 : max) << "the bottom minus one wraps to the top";
}

INSTANTIATE_TEST_SUITE_P(CarryInZeroAndOne, AdderCarry, ::testing::Values(0, 1),
                         [](const auto& info) { return "carry_in_" + std::to_string(info.param); });
