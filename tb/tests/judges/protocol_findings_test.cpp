// Every finding the protocol checker can emit (tb/sim/protocol_checker.cpp), errors and warnings,
// each provoked by a scripted external unit built to commit it and asserted by kind and count;
// a clean line raises none (HandshakeFindings.CleanLineRaisesNoFindingInAnyChecker).
#include <gtest/gtest.h>

#include "tests/judges/pin_script.hpp"

using namespace normgen;
using sc_core::SC_NS;
using sc_core::sc_time;
using test::PinScript;

namespace {

using Kinds = std::map<std::string, long long>;

tb::LineJob job_of(PinScript& s) { return s.job({0.2, -0.3, 0.9}, {0.8, 0.5, -0.1}, 12); }

// A line whose device side is the reference, with `mid_line` run by the external unit after
// the third strobe.
void line_with(PinScript& s, const std::function<void(PinScript&)>& mid_line) {
    const tb::LineJob job = job_of(s);
    const auto codes = s.reference_codes(job);
    s.load(job.setup);
    s.begin(job);
    s.start();
    s.wait_fall();
    s.busy(true);
    for (std::size_t k = 0; k < codes.size(); ++k) {
        if (k == 3) mid_line(s);
        s.strobe(codes[k]);
    }
    s.busy(false);
    s.end();
    sc_core::wait(2 * s.options.period);
}

}  // namespace

TEST(ProtocolFindings, WriteStrobeWhileBusyIsLoadWhileBusy) {
    const auto bench = test::run_script({}, [](PinScript& s) {
        line_with(s, [](PinScript& p) { p.low_pulse(p.pins.pin_28_write_n1, sc_time(20, SC_NS)); });
    });
    EXPECT_EQ(bench->protocol.errors().by_kind(), (Kinds{{"load-while-busy", 1}}));
    const auto found = test::findings_of("normgen/protocol", "load-while-busy");
    ASSERT_EQ(found.size(), 1u);
    EXPECT_NE(found[0].message.find("write strobe 28 fell"), std::string::npos) << found[0].message;
}

TEST(ProtocolFindings, CounterLoadWhileBusyIsLoadWhileBusy) {
    const auto bench = test::run_script({}, [](PinScript& s) {
        line_with(s, [](PinScript& p) { p.low_pulse(p.pins.pin_30_load_n, sc_time(20, SC_NS)); });
    });
    EXPECT_EQ(bench->protocol.errors().by_kind(), (Kinds{{"load-while-busy", 1}}));
    const auto found = test::findings_of("normgen/protocol", "load-while-busy");
    ASSERT_EQ(found.size(), 1u);
    EXPECT_NE(found[0].message.find("30 fell"), std::string::npos) << found[0].message;
}

TEST(ProtocolFindings, LoadHeldLowAtAClockEdgeMidLine) {
    const auto bench = test::run_script({}, [](PinScript& s) {
        line_with(s, [](PinScript& p) {
            p.pins.pin_30_load_n.write(false);
            p.wait_rise();
            p.wait_rise();
            p.pins.pin_30_load_n.write(true);
        });
    });
    // Falling mid-line is a load while busy; low at the clock edges, once per line.
    EXPECT_EQ(bench->protocol.errors().by_kind(), (Kinds{{"load-while-busy", 1}, {"load-held-low", 1}}));
    const auto found = test::findings_of("normgen/protocol", "load-held-low");
    ASSERT_EQ(found.size(), 1u);
    EXPECT_NE(found[0].message.find("at the clock edge"), std::string::npos) << found[0].message;
}

TEST(ProtocolFindings, LoadHeldLowWhenBusyRises) {
    const auto bench = test::run_script({}, [](PinScript& s) {
        const tb::LineJob job = job_of(s);
        s.load(job.setup);
        s.pins.pin_30_load_n.write(false);
        s.begin(job);
        s.start();
        s.wait_fall();
        s.busy(true);
        s.wait_fall();
        s.pins.pin_30_load_n.write(true);
        s.busy(false);
        s.end(tb::LineEnd::reset);
    });
    EXPECT_EQ(bench->protocol.errors().by_kind(), (Kinds{{"load-held-low", 1}}));
    const auto found = test::findings_of("normgen/protocol", "load-held-low");
    ASSERT_EQ(found.size(), 1u);
    EXPECT_NE(found[0].message.find("when 35 rose"), std::string::npos) << found[0].message;
}

TEST(ProtocolFindings, StartWithoutLoad) {
    const auto bench = test::run_script({}, [](PinScript& s) {
        const tb::LineJob job = job_of(s);
        s.play_line(job, s.reference_codes(job));
        s.begin(job);  // the same line again, without loading 30
        s.start();
        s.wait_fall();
        s.busy(true);
        for (const auto& c : s.reference_codes(job)) s.strobe(c);
        s.busy(false);
        s.end();
    });
    EXPECT_EQ(bench->protocol.errors().by_kind(), (Kinds{{"start-without-load", 1}}));
    EXPECT_EQ(bench->handshake.errors().count(), 0);
}

TEST(ProtocolFindings, ClockStoppedWhileBusy) {
    const auto bench = test::run_script({}, [](PinScript& s) {
        line_with(s, [](PinScript& p) {
            p.clock.stop();
            sc_core::wait(5 * p.options.period);
            p.clock.start();
        });
    });
    EXPECT_EQ(bench->protocol.errors().by_kind(), (Kinds{{"clock-stopped", 1}}));
}

TEST(ProtocolFindings, ResetWhileBusyAndOverlappingWritesAreWarnings) {
    const auto bench = test::run_script({}, [](PinScript& s) {
        const tb::LineJob job = job_of(s);
        // 28 falls while 27 is low.
        s.pins.pin_27_write_n0.write(false);
        sc_core::wait(sc_time(10, SC_NS));
        s.low_pulse(s.pins.pin_28_write_n1, sc_time(10, SC_NS));
        sc_core::wait(sc_time(10, SC_NS));
        s.pins.pin_27_write_n0.write(true);
        sc_core::wait(sc_time(100, SC_NS));
        s.load(job.setup);
        s.begin(job);
        s.start();
        s.wait_fall();
        s.busy(true);
        s.strobe(s.reference_codes(job)[0]);
        s.pins.pin_33_reset_n.write(false);
        sc_core::wait(sc_time(1, SC_NS));
        s.busy(false);  // as the device: 35 falls after the reset
        sc_core::wait(sc_time(29, SC_NS));
        s.pins.pin_33_reset_n.write(true);
        s.end(tb::LineEnd::reset);
    });
    EXPECT_EQ(bench->protocol.errors().warnings("overlapping-writes"), 1);
    EXPECT_EQ(bench->protocol.errors().warnings("reset-while-busy"), 1);
    EXPECT_EQ(bench->protocol.errors().count(), 0);  // warnings, not errors
    EXPECT_EQ(test::findings_of("normgen/protocol", "overlapping-writes").at(0).severity, sc_core::SC_WARNING);
    EXPECT_EQ(test::findings_of("normgen/protocol", "reset-while-busy").at(0).severity, sc_core::SC_WARNING);
}
