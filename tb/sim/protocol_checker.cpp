#include "sim/protocol_checker.hpp"

#include <normgen/pin/process.hpp>

namespace normgen::tb {

using sc_core::sc_time;

ProtocolChecker::ProtocolChecker(sc_core::sc_module_name name, sc_time clock_period)
    : sc_module(name), clock_limit_(1.5 * clock_period) {
    using pin::FirstRun;
    pin::spawn_method(*this, &ProtocolChecker::on_write_strobe, "on_write_strobe",
                      {pin_27_write_n0.neg(), pin_28_write_n1.neg(), pin_29_write_cos.neg()}, FirstRun::on_trigger);
    pin::spawn_method(*this, &ProtocolChecker::on_load, "on_load", {pin_30_load_n.neg()}, FirstRun::on_trigger);
    pin::spawn_method(*this, &ProtocolChecker::on_start, "on_start", {pin_31_start_n.neg()}, FirstRun::on_trigger);
    pin::spawn_method(*this, &ProtocolChecker::on_clock, "on_clock", {pin_32_clock.pos()}, FirstRun::on_trigger);
    pin::spawn_method(*this, &ProtocolChecker::on_reset, "on_reset", {pin_33_reset_n.neg()}, FirstRun::on_trigger);
    pin::spawn_method(*this, &ProtocolChecker::on_busy, "on_busy", {pin_35_busy.pos()}, FirstRun::on_trigger);
    pin::spawn_method(*this, &ProtocolChecker::watch_clock, "watch_clock", {pin_35_busy.pos()}, FirstRun::on_trigger);
}

std::string ProtocolChecker::now() const { return sc_core::sc_time_stamp().to_string(); }

void ProtocolChecker::on_write_strobe() {
    const pin::WireIn* strobes[] = {&pin_27_write_n0, &pin_28_write_n1, &pin_29_write_cos};
    const char* names[] = {"27", "28", "29"};
    int low = 0;
    for (const pin::WireIn* s : strobes) low += s->read() ? 0 : 1;
    for (int i = 0; i < 3; ++i) {
        if (!strobes[i]->negedge()) continue;
        if (pin_35_busy.read())
            errors_.error("load-while-busy", std::string("write strobe ") + names[i] + " fell at " + now() +
                                                 " while 35 = 1: the register takes it mid-line");
        if (low > 1)
            errors_.warning("overlapping-writes", std::string("write strobe ") + names[i] + " fell at " + now() +
                                                      " while another of 27/28/29 is low");
    }
}

void ProtocolChecker::on_load() {
    if (pin_35_busy.read())
        errors_.error("load-while-busy", "30 fell at " + now() + " while 35 = 1: counter 14 reloads mid-line");
    loaded_ = true;
}

void ProtocolChecker::on_start() {
    if (pin_35_busy.read()) return;  // start-while-busy: the handshake checker's finding
    if (!loaded_)
        errors_.error(
            "start-without-load",
            "Start on 31 at " + now() + " with no load on 30 since the last line: counter 14 runs from what it holds");
    loaded_ = false;
}

void ProtocolChecker::on_clock() {
    last_clock_edge_ = sc_core::sc_time_stamp();
    if (pin_35_busy.read() && !pin_30_load_n.read() && !held_low_reported_) {
        held_low_reported_ = true;
        errors_.error("load-held-low", "30 low at the clock edge at " + now() +
                                           " while 35 = 1: counter 14 reloads every clock, the line cannot end");
    }
}

void ProtocolChecker::on_reset() {
    if (pin_35_busy.read())
        errors_.warning("reset-while-busy", "33 fell at " + now() + " while 35 = 1: the line is abandoned");
    loaded_ = false;
}

void ProtocolChecker::on_busy() {
    held_low_reported_ = stop_reported_ = false;
    if (!pin_30_load_n.read()) {
        held_low_reported_ = true;
        errors_.error("load-held-low", "30 low when 35 rose at " + now() + ": counter 14 reloads every clock");
    }
}

// While 35 = 1, wakes every clock_limit_ and looks at the time of the last rising edge of 32.
void ProtocolChecker::watch_clock() {
    if (!pin_35_busy.read()) {
        next_trigger(pin_35_busy.posedge_event());
        return;
    }
    const sc_time t = sc_core::sc_time_stamp();
    if (!stop_reported_ && t - last_clock_edge_ > clock_limit_) {
        stop_reported_ = true;
        errors_.error("clock-stopped", "no rising edge on 32 since " + last_clock_edge_.to_string() + " (now " +
                                           t.to_string() + ") while 35 = 1");
    }
    next_trigger(clock_limit_);
}

}  // namespace normgen::tb
