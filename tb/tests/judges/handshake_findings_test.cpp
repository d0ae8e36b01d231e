// Every finding the handshake checker can emit (tb/sim/handshake_checker.cpp), each provoked by a
// scripted device built to commit it, asserted by kind and count with the checker's whole list of
// kinds; a clean line raises none. Also the scoreboard and handshake together on a lost and an
// extra strobe.
#include <gtest/gtest.h>

#include "tests/judges/pin_script.hpp"

using namespace normgen;
using test::PinScript;

namespace {

using Kinds = std::map<std::string, long long>;

tb::LineJob job_of(PinScript& s) { return s.job({0.2, -0.3, 0.9}, {0.8, 0.5, -0.1}, 12); }

}  // namespace

TEST(HandshakeFindings, CleanLineRaisesNoFindingInAnyChecker) {
    test::ScriptOptions o;
    o.timing = tb::TimingLimits::for_ttl();
    const auto bench = test::run_script(o, [](PinScript& s) {
        const tb::LineJob job = job_of(s);
        s.play_line(job, s.reference_codes(job));
        s.play_line(job, s.reference_codes(job));
    });
    EXPECT_EQ(bench->handshake.errors().count(), 0);
    EXPECT_EQ(bench->protocol.errors().count(), 0);
    EXPECT_EQ(bench->scoreboard.errors().count(), 0);
    EXPECT_EQ(bench->timing->errors().count(), 0);
    EXPECT_EQ(bench->scoreboard.summary().normals, 20);
    EXPECT_EQ(bench->handshake.figures().strobes_per_line, (std::vector<long long>{10, 10}));
    EXPECT_GT(bench->timing->record().checked_edges, 20);
}

TEST(HandshakeFindings, MissingLastStrobeIsAStrobeCount) {
    const auto bench = test::run_script({}, [](PinScript& s) {
        const tb::LineJob job = job_of(s);
        auto codes = s.reference_codes(job);
        codes.pop_back();
        s.play_line(job, codes);
    });
    EXPECT_EQ(bench->handshake.errors().by_kind(), (Kinds{{"strobe-count", 1}}));
    const auto found = test::findings_of("normgen/handshake", "strobe-count");
    ASSERT_EQ(found.size(), 1u);
    EXPECT_NE(found[0].message.find("gave 9 strobes on 34, expected 10"), std::string::npos) << found[0].message;
    EXPECT_EQ(bench->scoreboard.summary().mismatches, 0);  // the nine it saw are right
}

TEST(HandshakeFindings, ExtraStrobeIsAStrobeCount) {
    const auto bench = test::run_script({}, [](PinScript& s) {
        tb::LineJob job = job_of(s);
        tb::LineJob longer = job;
        longer.expected_strobes += 1;
        s.play_line(job, s.reference_codes(longer));
    });
    EXPECT_EQ(bench->handshake.errors().by_kind(), (Kinds{{"strobe-count", 1}}));
    const auto found = test::findings_of("normgen/handshake", "strobe-count");
    ASSERT_EQ(found.size(), 1u);
    EXPECT_NE(found[0].message.find("gave 11 strobes on 34, expected 10"), std::string::npos) << found[0].message;
}

TEST(HandshakeFindings, StartWhileBusy) {
    const auto bench = test::run_script({}, [](PinScript& s) {
        const tb::LineJob job = job_of(s);
        const auto codes = s.reference_codes(job);
        s.load(job.setup);
        s.begin(job);
        s.start();
        s.wait_fall();
        s.busy(true);
        for (std::size_t k = 0; k < codes.size(); ++k) {
            if (k == 3) s.start();
            s.strobe(codes[k]);
        }
        s.busy(false);
        s.end();
    });
    EXPECT_EQ(bench->handshake.errors().by_kind(), (Kinds{{"start-while-busy", 1}}));
    EXPECT_EQ(bench->scoreboard.summary().mismatches, 0);
}

TEST(HandshakeFindings, BusyThroughReset) {
    const auto bench = test::run_script({}, [](PinScript& s) {
        const tb::LineJob job = job_of(s);
        const auto codes = s.reference_codes(job);
        s.load(job.setup);
        s.begin(job);
        s.start();
        s.wait_fall();
        s.busy(true);
        for (int k = 0; k < 3; ++k) s.strobe(codes[k]);
        s.reset_pulse();  // the device ignores it: 35 stays 1
        s.end(tb::LineEnd::reset);
        sc_core::wait(s.options.period);
        s.busy(false);
    });
    EXPECT_EQ(bench->handshake.errors().by_kind(), (Kinds{{"busy-through-reset", 1}}));
    EXPECT_EQ(bench->protocol.errors().warnings("reset-while-busy"), 1);
}

// 34 pulses after Start but before 35 rises: the scoreboard has no line yet either.
TEST(HandshakeFindings, StrobeWhileIdle) {
    const auto bench = test::run_script({}, [](PinScript& s) {
        const tb::LineJob job = job_of(s);
        const auto codes = s.reference_codes(job);
        s.load(job.setup);
        s.start();
        s.strobe(codes[0]);
        s.begin(job);
        s.busy(true);
        for (const auto& c : codes) s.strobe(c);
        s.busy(false);
        s.end();
    });
    EXPECT_EQ(bench->handshake.errors().by_kind(), (Kinds{{"strobe-while-idle", 1}}));
    EXPECT_EQ(bench->scoreboard.errors().by_kind(), (Kinds{{"strobe-outside-line", 1}}));
}

// 35 rises with no Start on 31, then 34 strobes.
TEST(HandshakeFindings, BusyAndStrobeWithoutStart) {
    const auto bench = test::run_script({}, [](PinScript& s) {
        const tb::LineJob job = job_of(s);
        s.load(job.setup);
        s.begin(job);
        s.wait_fall();
        s.busy(true);
        for (const auto& c : s.reference_codes(job)) s.strobe(c);
        s.busy(false);
        s.end();
    });
    EXPECT_EQ(bench->handshake.errors().by_kind(), (Kinds{{"busy-without-start", 1}, {"strobe-without-start", 10}}));
}

TEST(HandshakeFindings, BusyWithoutStart) {
    const auto bench = test::run_script({}, [](PinScript& s) {
        s.wait_fall();
        s.busy(true);
        s.wait_fall();
        s.busy(false);
    });
    EXPECT_EQ(bench->handshake.errors().by_kind(), (Kinds{{"busy-without-start", 1}}));
    EXPECT_EQ(bench->protocol.errors().by_kind(), Kinds{});
}
