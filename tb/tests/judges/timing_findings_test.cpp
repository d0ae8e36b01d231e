// Every finding the timing checker can emit on the pins (tb/sim/timing_checker.cpp and
// edge_checks.cpp): the window kinds (setup, hold, race) at the strobe on 34, a glitch, the
// handshake limits (strobe-period, strobe-width, start-late, end-late) and the static path check,
// each provoked by a scripted device and asserted by kind and count. The register kinds of open
// point 10 and the checker on the real device: judges_device_test.cpp.
#include <gtest/gtest.h>

#include "tests/judges/pin_script.hpp"

using namespace normgen;
using sc_core::SC_NS;
using sc_core::sc_time;
using test::PinScript;

namespace {

using Kinds = std::map<std::string, long long>;
using Codes = std::array<ref::code_t, 3>;

test::ScriptOptions ttl() {
    test::ScriptOptions o;
    o.timing = tb::TimingLimits::for_ttl();  // set-up 20 ns, hold 5 ns, narrowest pulse 20 ns
    return o;
}

// A line with strobe k played by `odd` instead of PinScript::strobe; the others as the device.
void line_with(PinScript& s, std::size_t k_odd, const std::function<void(PinScript&, const std::vector<Codes>&)>& odd,
               const std::function<void(PinScript&)>& before_end = {}) {
    const tb::LineJob job = s.job({0.2, -0.3, 0.9}, {0.8, 0.5, -0.1}, 12);
    const auto codes = s.reference_codes(job);
    s.load(job.setup);
    s.begin(job);
    s.start();
    s.wait_fall();
    s.busy(true);
    for (std::size_t k = 0; k < codes.size(); ++k) {
        if (k == k_odd) odd(s, std::vector<Codes>(codes.begin() + static_cast<std::ptrdiff_t>(k), codes.end()));
        else s.strobe(codes[k]);
    }
    if (before_end) before_end(s);
    s.busy(false);
    sc_core::wait(sc_time(10, SC_NS));
    s.end();
    sc_core::wait(3 * s.options.period);
}

void write_codes(PinScript& s, const Codes& c) {
    s.pins.pin_24_x.write(c[0]);
    s.pins.pin_25_y.write(c[1]);
    s.pins.pin_26_z.write(c[2]);
}

Kinds timing_kinds(const PinScript& s) { return s.timing->errors().by_kind(); }

}  // namespace

// Pins 24-26 change 10 ns before 34 rises (the limit is 20 ns).
TEST(TimingFindings, DataLateBeforeTheStrobeIsSetup) {
    const auto bench = test::run_script(ttl(), [](PinScript& s) {
        line_with(s, 4, [](PinScript& p, const std::vector<Codes>& c) {
            write_codes(p, {c[0][0] + 5, c[0][1] + 5, c[0][2] + 5});
            sc_core::wait(sc_time(40, SC_NS));
            write_codes(p, c[0]);
            p.wait_rise();
            p.pins.pin_34_valid.write(true);
            p.wait_fall();
            p.pins.pin_34_valid.write(false);
        });
    });
    EXPECT_EQ(timing_kinds(*bench), (Kinds{{"setup", 1}}));
    const auto found = test::findings_of("normgen/timing", "setup");
    ASSERT_EQ(found.size(), 1u);
    EXPECT_NE(found[0].message.find("pin_34 strobe: pin_2"), std::string::npos) << found[0].message;
    EXPECT_NE(found[0].message.find("changed 10 ns before the edge"), std::string::npos) << found[0].message;
    EXPECT_EQ(bench->scoreboard.summary().mismatches, 0);  // sampled right: only the window is wrong
}

// Pin 24 changes 2 ns after 34 rises (the limit is 5 ns).
TEST(TimingFindings, DataEarlyAfterTheStrobeIsHold) {
    const auto bench = test::run_script(ttl(), [](PinScript& s) {
        line_with(s, 4, [](PinScript& p, const std::vector<Codes>& c) {
            write_codes(p, c[0]);
            p.wait_rise();
            p.pins.pin_34_valid.write(true);
            sc_core::wait(sc_time(2, SC_NS));
            p.pins.pin_24_x.write(c[1][0]);  // the next normal's x, early
            p.wait_fall();
            p.pins.pin_34_valid.write(false);
        });
    });
    EXPECT_EQ(timing_kinds(*bench), (Kinds{{"hold", 1}}));
    const auto found = test::findings_of("normgen/timing", "hold");
    ASSERT_EQ(found.size(), 1u);
    EXPECT_NE(found[0].message.find("pin_24_x changed 2 ns after the edge"), std::string::npos) << found[0].message;
}

// Pin 24 changes in the same delta cycle as 34 rises.
TEST(TimingFindings, DataWithTheStrobeIsARace) {
    const auto bench = test::run_script(ttl(), [](PinScript& s) {
        line_with(s, 4, [](PinScript& p, const std::vector<Codes>& c) {
            p.pins.pin_25_y.write(c[0][1]);
            p.pins.pin_26_z.write(c[0][2]);
            p.wait_rise();
            p.pins.pin_24_x.write(c[0][0]);
            p.pins.pin_34_valid.write(true);
            p.wait_fall();
            p.pins.pin_34_valid.write(false);
        });
    });
    EXPECT_EQ(timing_kinds(*bench), (Kinds{{"race", 1}}));
    const auto found = test::findings_of("normgen/timing", "race");
    ASSERT_EQ(found.size(), 1u);
    EXPECT_NE(found[0].message.find("pin_24_x changed at the same instant"), std::string::npos) << found[0].message;
}

// A 5 ns pulse on 34 after the line (the narrowest that is not a glitch is 20 ns): also a strobe
// the handshake checker and the scoreboard report, and one 5 ns wide.
TEST(TimingFindings, NarrowPulseIsAGlitch) {
    const auto bench = test::run_script(ttl(), [](PinScript& s) {
        line_with(s, 99, {});
        s.pins.pin_34_valid.write(true);
        sc_core::wait(sc_time(5, SC_NS));
        s.pins.pin_34_valid.write(false);
        sc_core::wait(s.options.period);
    });
    EXPECT_EQ(timing_kinds(*bench), (Kinds{{"glitch", 1}, {"strobe-width", 1}}));
    const auto found = test::findings_of("normgen/timing", "glitch");
    ASSERT_EQ(found.size(), 1u);
    EXPECT_NE(found[0].message.find("pin_34_valid (high) pulse of 5 ns"), std::string::npos) << found[0].message;
    EXPECT_EQ(bench->handshake.errors().by_kind(), (Kinds{{"strobe-while-idle", 1}, {"strobe-without-start", 1}}));
}

// One clock period with no strobe mid-line: the longest strobe period is two clock periods.
TEST(TimingFindings, SkippedClockIsAStrobePeriod) {
    const auto bench = test::run_script(ttl(), [](PinScript& s) {
        line_with(s, 4, [](PinScript& p, const std::vector<Codes>& c) {
            p.wait_rise();
            p.wait_fall();
            p.strobe(c[0]);
        });
    });
    EXPECT_EQ(timing_kinds(*bench), (Kinds{{"strobe-period", 1}}));
    const auto found = test::findings_of("normgen/timing", "strobe-period");
    ASSERT_EQ(found.size(), 1u);
    EXPECT_NE(found[0].message.find("strobe period on 34 is 100 ns .. 200 ns"), std::string::npos) << found[0].message;
}

// One strobe shorter than the high phase of 32.
TEST(TimingFindings, ShortStrobeIsAStrobeWidth) {
    const auto bench = test::run_script(ttl(), [](PinScript& s) {
        line_with(s, 4, [](PinScript& p, const std::vector<Codes>& c) {
            write_codes(p, c[0]);
            p.wait_rise();
            p.pins.pin_34_valid.write(true);
            sc_core::wait(sc_time(30, SC_NS));
            p.pins.pin_34_valid.write(false);
            p.wait_fall();
        });
    });
    EXPECT_EQ(timing_kinds(*bench), (Kinds{{"strobe-width", 1}}));
    const auto found = test::findings_of("normgen/timing", "strobe-width");
    ASSERT_EQ(found.size(), 1u);
    EXPECT_NE(found[0].message.find("strobe width on 34 is 30 ns .. 50 ns"), std::string::npos) << found[0].message;
}

// 35 rises three falling edges after Start (the limit is two clock periods).
TEST(TimingFindings, LateBusyIsStartLate) {
    const auto bench = test::run_script(ttl(), [](PinScript& s) {
        const tb::LineJob job = s.job({0.2, -0.3, 0.9}, {0.8, 0.5, -0.1}, 12);
        s.load(job.setup);
        s.begin(job);
        s.start();
        for (int k = 0; k < 3; ++k) s.wait_fall();
        s.busy(true);
        for (const auto& c : s.reference_codes(job)) s.strobe(c);
        s.busy(false);
        s.end();
    });
    EXPECT_EQ(timing_kinds(*bench), (Kinds{{"start-late", 1}}));
    ASSERT_EQ(test::findings_of("normgen/timing", "start-late").size(), 1u);
}

// 35 falls one clock period after the falling edge that ends the last strobe: 150 ns after its
// rising edge, between the limit (one period) and twice it.
TEST(TimingFindings, LateIdleIsEndLate) {
    const auto bench =
        test::run_script(ttl(), [](PinScript& s) { line_with(s, 99, {}, [](PinScript& p) { p.wait_fall(); }); });
    EXPECT_EQ(timing_kinds(*bench), (Kinds{{"end-late", 1}}));
    const auto found = test::findings_of("normgen/timing", "end-late");
    ASSERT_EQ(found.size(), 1u);
    EXPECT_NE(found[0].message.find("last strobe -> 35 falls took 150 ns"), std::string::npos) << found[0].message;
}

// At the limits exactly: 35 rises two clock periods after Start begins and falls one period after
// the last strobe rose. Neither is late.
TEST(TimingFindings, BusyAndIdleAtTheirLimitsAreOnTime) {
    const auto bench = test::run_script(ttl(), [](PinScript& s) {
        const tb::LineJob job = s.job({0.2, -0.3, 0.9}, {0.8, 0.5, -0.1}, 12);
        s.load(job.setup);
        s.begin(job);
        s.wait_fall();
        s.start();                                     // 30 ns of the period after a falling edge
        sc_core::wait(2 * s.options.period - sc_time(30, SC_NS));
        s.busy(true);                                  // 200 ns after Start began
        for (const auto& c : s.reference_codes(job)) s.strobe(c);
        sc_core::wait(sc_time(50, SC_NS));
        s.busy(false);                                 // 100 ns after the last strobe rose
        s.end();
    });
    EXPECT_EQ(timing_kinds(*bench), Kinds{});
    EXPECT_EQ(*bench->handshake.figures().start_to_busy.max, sc_time(200, SC_NS));
    EXPECT_EQ(*bench->handshake.figures().last_strobe_to_idle.max, sc_time(100, SC_NS));
}

// The static path check: typical 74LS delays do not fit a 100 ns clock; they fit 1000 ns.
TEST(TimingFindings, TypicalDelaysAtA100nsClockArePaths) {
    test::ScriptOptions o = ttl();
    o.delays = pin::DelayProfile::typical(o.config.arith.width);
    const auto bench = test::run_script(o, [](PinScript& s) { line_with(s, 99, {}); });
    const Kinds kinds = timing_kinds(*bench);
    ASSERT_EQ(kinds.size(), 1u);
    EXPECT_GE(kinds.at("path"), 1);
    for (const auto& f : test::findings_of("normgen/timing", "path"))
        EXPECT_NE(f.message.find("slack -"), std::string::npos) << f.message;
}

TEST(TimingFindings, TypicalDelaysAtA1000nsClockAreClean) {
    test::ScriptOptions o = ttl();
    o.delays = pin::DelayProfile::typical(o.config.arith.width);
    o.period = sc_time(1000, SC_NS);
    const auto bench = test::run_script(o, [](PinScript& s) { line_with(s, 99, {}); }, sc_time(2, sc_core::SC_MS));
    EXPECT_EQ(timing_kinds(*bench), Kinds{});
    EXPECT_EQ(bench->handshake.errors().count() + bench->protocol.errors().count(), 0);
    EXPECT_EQ(bench->scoreboard.summary().normals, 10);
}
