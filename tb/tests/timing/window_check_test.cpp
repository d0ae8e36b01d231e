// The generic timing checks on a harness that injects violations: a data change inside the
// set-up and hold windows of a write edge, a change at the edge's instant, and glitches.
#include <gtest/gtest.h>

#include <functional>

#include <normgen/pin/process.hpp>
#include "sim/timing_checker.hpp"

namespace normgen::tb {
namespace {

using sc_core::SC_NS;
using sc_core::sc_time;

const TimingLimits limits{sc_time(20, SC_NS), sc_time(5, SC_NS), sc_time(20, SC_NS)};

// A write strobe, a data bus and a wire under check, driven by `script` in a thread.
struct Harness : sc_core::sc_module {
    pin::Wire edge{"edge"}, wire{"wire"};
    pin::Bus data{"data"};
    std::vector<TimingViolation> found;
    WindowCheck window{"register_under_test", edge, {{"data", &data}}, limits, [this](const TimingViolation& v) {
                           found.push_back(v);
                       }};
    PulseCheck pulses{"wire", wire, limits.min_pulse, [this](const TimingViolation& v) { found.push_back(v); }};
    std::function<void(Harness&)> script;

    Harness(sc_core::sc_module_name name, std::function<void(Harness&)> s) : sc_module(name), script(std::move(s)) {
        pin::spawn_thread(*this, &Harness::run, "run");
    }
    void run() {
        wait(sc_time(100, SC_NS));
        script(*this);
    }
    void pulse(pin::Wire& w, sc_time width) {
        w.write(!w.read());
        wait(width);
        w.write(!w.read());
    }
};

std::vector<TimingViolation> run_script(std::function<void(Harness&)> script) {
    Harness h("harness", std::move(script));
    sc_core::sc_start(sc_time(1, sc_core::SC_US));
    return h.found;
}

TEST(WindowCheck, CatchesInjectedSetupViolation) {
    const auto found = run_script([](Harness& h) {
        h.data.write(1);
        sc_core::wait(sc_time(8, SC_NS));  // 8 ns before the edge: inside the 20 ns set-up window
        h.pulse(h.edge, sc_time(50, SC_NS));
    });
    ASSERT_EQ(found.size(), 1u);
    EXPECT_EQ(found[0].kind, "setup");
    EXPECT_EQ(found[0].where, "register_under_test");
    EXPECT_EQ(found[0].edge_time - found[0].change_time, sc_time(8, SC_NS));
}

TEST(WindowCheck, CatchesInjectedHoldViolation) {
    const auto found = run_script([](Harness& h) {
        h.edge.write(true);
        sc_core::wait(sc_time(3, SC_NS));  // 3 ns after the edge: inside the 5 ns hold window
        h.data.write(7);
    });
    ASSERT_EQ(found.size(), 1u);
    EXPECT_EQ(found[0].kind, "hold");
    EXPECT_EQ(found[0].change_time - found[0].edge_time, sc_time(3, SC_NS));
}

TEST(WindowCheck, CatchesSameInstantRace) {
    const auto found = run_script([](Harness& h) {
        h.data.write(3);
        h.edge.write(true);  // same delta cycle as the data
    });
    ASSERT_EQ(found.size(), 1u);
    EXPECT_EQ(found[0].kind, "race");
}

TEST(WindowCheck, AcceptsDataOutsideTheWindows) {
    const auto found = run_script([](Harness& h) {
        h.data.write(1);
        sc_core::wait(limits.setup);  // exactly the set-up time: allowed
        h.edge.write(true);
        sc_core::wait(limits.hold);   // exactly the hold time: allowed
        h.data.write(2);
        h.edge.write(false);
    });
    EXPECT_TRUE(found.empty()) << found.front().message();
}

TEST(PulseCheck, CatchesInjectedGlitchAndZeroWidthPulse) {
    const auto found = run_script([](Harness& h) {
        h.pulse(h.wire, sc_time(3, SC_NS));   // a 3 ns glitch
        sc_core::wait(sc_time(100, SC_NS));
        h.pulse(h.wire, sc_time(50, SC_NS));  // a clean pulse
        sc_core::wait(sc_time(100, SC_NS));
        h.wire.write(true);                   // a zero-width pulse: up and down in consecutive deltas
        sc_core::wait(sc_core::SC_ZERO_TIME);
        h.wire.write(false);
    });
    ASSERT_EQ(found.size(), 2u);
    EXPECT_EQ(found[0].kind, "glitch");
    EXPECT_EQ(found[0].change_time - found[0].edge_time, sc_time(3, SC_NS));
    EXPECT_EQ(found[1].change_time, found[1].edge_time);
}

}  // namespace
}  // namespace normgen::tb
