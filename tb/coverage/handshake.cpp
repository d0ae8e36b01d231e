#include "coverage/handshake.hpp"

#include "coverage/model.hpp"

namespace normgen::coverage {

namespace {
constexpr double transition(int from, int to) { return 4 * from + to; }
constexpr int idle = 0, busy = 1, strobe_idle = 2, strobe = 3;  // 2 * pin 34 + pin 35
}  // namespace

Covergroup make_handshake() {
    Covergroup g("handshake");
    g.coverpoint("transition_34_35")
        .value("idle_to_busy", transition(idle, busy))
        .value("busy_to_strobe", transition(busy, strobe))
        .value("strobe_to_busy", transition(strobe, busy))
        .value("busy_to_idle", transition(busy, idle))
        // A reset on 33 during a strobe: 35 falls with 34, or before it.
        .value("strobe_to_idle", transition(strobe, idle))
        .value("busy_fall_during_strobe", transition(strobe, strobe_idle))
        .value("strobe_fall_after_busy", transition(strobe_idle, idle))
        // 34 rising while 35 is low or falling (what the handshake checker reports as strobe-while-idle),
        // and 35 rising while 34 is still high from a line a reset ended.
        .bin(
            "strobe_while_idle",
            [](double t) { return t == transition(idle, strobe_idle) || t == transition(busy, strobe_idle); },
            BinKind::illegal)
        .value("strobe_with_busy_rise", transition(idle, strobe), BinKind::illegal)
        .bin(
            "busy_rise_during_strobe",
            [](double t) { return t == transition(strobe_idle, busy) || t == transition(strobe_idle, strobe); },
            BinKind::illegal);
    g.coverpoint("busy_fall")
        .value("without_strobe", static_cast<double>(BusyFall::without_strobe), BinKind::illegal)
        .value("after_last_strobe", static_cast<double>(BusyFall::after_last_strobe))
        .value("by_reset_mid_line", static_cast<double>(BusyFall::by_reset_mid_line))
        .value("by_reset_before_strobe", static_cast<double>(BusyFall::by_reset_before_strobe));
    g.coverpoint("line_start").enumerated({"first", "back_to_back", "after_reset"});
    g.coverpoint("start").enumerated({"while_idle", "while_busy"});
    return g;
}

void sample_handshake_transition(int from, int to) {
    if (active()) model().handshake.sample({{"transition_34_35", transition(from, to)}});
}

void sample_busy_fall(BusyFall how) {
    if (active()) model().handshake.sample({{"busy_fall", static_cast<double>(how)}});
}

void sample_line_start(LineStart how) {
    if (active()) model().handshake.sample({{"line_start", static_cast<double>(how)}});
}

void sample_start(bool while_busy) {
    if (active()) model().handshake.sample({{"start", while_busy ? 1.0 : 0.0}});
}

}  // namespace normgen::coverage
