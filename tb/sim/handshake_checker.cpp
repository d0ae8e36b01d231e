#include "sim/handshake_checker.hpp"

#include <normgen/pin/process.hpp>
#include "coverage/handshake.hpp"
#include "coverage/misuse.hpp"

namespace normgen::tb {

using sc_core::sc_time;
using sc_core::sc_time_stamp;

void TimeRange::add(const sc_time& t) {
    if (!min || t < *min) min = t;
    if (!max || t > *max) max = t;
    ++samples;
}

std::string TimeRange::to_string() const {
    if (!samples) return "-";
    return *min == *max ? min->to_string() : min->to_string() + " .. " + max->to_string();
}

HandshakeChecker::HandshakeChecker(sc_core::sc_module_name name) : sc_module(name) {
    using pin::FirstRun;
    pin::spawn_method(*this, &HandshakeChecker::on_start, "on_start", {pin_31_start_n.neg()}, FirstRun::on_trigger);
    pin::spawn_method(*this, &HandshakeChecker::on_reset_release, "on_reset_release", {pin_33_reset_n.pos()},
                      FirstRun::on_trigger);
    pin::spawn_method(*this, &HandshakeChecker::on_valid, "on_valid", {pin_34_valid}, FirstRun::on_trigger);
    pin::spawn_method(*this, &HandshakeChecker::on_busy, "on_busy", {pin_35_busy}, FirstRun::on_trigger);
}

void HandshakeChecker::begin_line(const LineJob& job) {
    job_ = job;
    strobes_ = 0;
    strobe_in_line_ = false;
    coverage::sample_line_start(lines_begun_++ == 0 ? coverage::LineStart::first
                                : reset_since_line_ ? coverage::LineStart::after_reset
                                                    : coverage::LineStart::back_to_back);
    reset_since_line_ = false;
}

void HandshakeChecker::end_line(LineEnd how) {
    if (!job_) return;
    figures_.strobes_per_line.push_back(strobes_);
    coverage::sample_misuse({static_cast<int>(job_->misuse), is_mid_line(job_->misuse), job_->after_strobes,
                             job_->expected_strobes, static_cast<int>(how)});
    if (how == LineEnd::finished && strobes_ != job_->expected_strobes)
        errors_.error("strobe-count", "line of n=" + std::to_string(job_->setup.pixels) + " gave " +
                                          std::to_string(strobes_) + " strobes on 34, expected " +
                                          std::to_string(job_->expected_strobes));
    job_.reset();
}

void HandshakeChecker::on_start() {
    coverage::sample_start(pin_35_busy.read());
    if (pin_35_busy.read())
        errors_.error("start-while-busy", "Start on 31 at " + sc_time_stamp().to_string() + " while 35 = 1");
    start_seen_ = true;
    start_time_ = sc_time_stamp();
}

void HandshakeChecker::on_reset_release() {
    if (pin_35_busy.read())
        errors_.error("busy-through-reset",
                      "35 = 1 after the reset pulse on 33 ended at " + sc_time_stamp().to_string());
    start_seen_ = false;
    reset_since_line_ = true;
}

void HandshakeChecker::sample_pins() {
    const int now = 2 * pin_34_valid.read() + pin_35_busy.read();
    if (now != pins_34_35_) coverage::sample_handshake_transition(pins_34_35_, now);
    pins_34_35_ = now;
}

void HandshakeChecker::on_valid() {
    const sc_time now = sc_time_stamp();
    sample_pins();
    if (!pin_34_valid.read()) {
        figures_.strobe_width.add(now - strobe_rise_);
        return;
    }
    if (!pin_35_busy.read()) errors_.error("strobe-while-idle", "34 rose at " + now.to_string() + " while 35 = 0");
    if (!start_seen_)
        errors_.error("strobe-without-start", "34 rose at " + now.to_string() + " with no Start since 35 was last 0");
    if (strobe_in_line_) figures_.strobe_period.add(now - last_strobe_);
    strobe_in_line_ = true;
    strobe_rise_ = last_strobe_ = now;
    ++strobes_;
}

void HandshakeChecker::on_busy() {
    const sc_time now = sc_time_stamp();
    sample_pins();
    if (pin_35_busy.read()) {
        if (!start_seen_) errors_.error("busy-without-start", "35 rose at " + now.to_string() + " with no Start on 31");
        else figures_.start_to_busy.add(now - start_time_);
        return;
    }
    if (strobe_in_line_ && pin_33_reset_n.read()) figures_.last_strobe_to_idle.add(now - last_strobe_);
    using coverage::BusyFall;
    if (!pin_33_reset_n.read())
        coverage::sample_busy_fall(strobe_in_line_ ? BusyFall::by_reset_mid_line : BusyFall::by_reset_before_strobe);
    else if (!pin_34_valid.read())
        coverage::sample_busy_fall(strobe_in_line_ ? BusyFall::after_last_strobe : BusyFall::without_strobe);
    strobe_in_line_ = false;
    start_seen_ = false;
}

}  // namespace normgen::tb
