#include "tlm/pin_transactor.hpp"

#include <normgen/pin/process.hpp>

namespace normgen::tb {

using sc_core::sc_time;
using sc_core::sc_time_stamp;

namespace {
constexpr long long deadline_margin_cycles = 8;  // beyond the line's expected end: the device is stuck
}

PinTransactor::PinTransactor(sc_core::sc_module_name name, const DeviceConfig& config, sc_time clock_period,
                             const tlm_model::SequenceTiming& timing, std::uint64_t fifo_depth)
    : RegisterTarget(name, config, fifo_depth),
      pins_("net_"),
      device_("device", config),
      clock_("clock_32", clock_period),
      monitor_("monitor"),
      timeline_(clock_period),
      sequence_(timing) {
    timing_.setup = timing.setup;
    timing_.pulse = timing.pulse;
    timing_.hold = timing.hold;

    pins_.bind(device_);
    pins_.bind(monitor_);
    pins_.bind(*this);  // the DriverPorts
    clock_.clock(pins_.pin_32_clock);
    monitor_.add_listener(*this);

    pin::spawn_method(*this, &PinTransactor::on_busy_fall, "on_busy_fall", {pins_.pin_35_busy.negedge_event()},
                      pin::FirstRun::on_trigger);
}

void PinTransactor::synchronise(sc_time& delay) {
    if (delay == sc_core::SC_ZERO_TIME) return;
    wait(delay);
    delay = sc_core::SC_ZERO_TIME;
}

tlm::tlm_response_status PinTransactor::start_line(const ref::LineSetup& line, sc_time&) {
    const DeviceConfig& c = config();
    const tlm_model::LineTimes expected =
        tlm_model::line_times(sc_time_stamp(), sequence_, c.variant.start_edge, timeline_,
                              tlm_model::strobes_for_count(static_cast<std::uint64_t>(line.counter), c.counter_width));
    deadline_ = expected.busy_fall + static_cast<double>(deadline_margin_cycles) * timeline_.cycle();
    line_active_ = true;  // before the pulses: a fast clock may end the line within Start's hold
    load_line(*this, line, timing_);
    low_pulse(pin_31_start_n, timing_);
    return tlm::TLM_OK_RESPONSE;
}

void PinTransactor::reset_device(sc_time&) {
    low_pulse(pin_33_reset_n, timing_);
    line_active_ = false;
    timed_out_ = false;
}

template <typename Events>
bool PinTransactor::wait_before_deadline(const Events& events) {
    const sc_time now = sc_time_stamp();
    if (now < deadline_) {
        wait(deadline_ - now, events);
        if (sc_time_stamp() < deadline_) return true;
    }
    SC_REPORT_ERROR(
        "normgen/transactor",
        ("35 did not fall by " + deadline_.to_string() + ": the pin-level device never ended the line").c_str());
    timed_out_ = true;
    line_active_ = false;
    return false;
}

void PinTransactor::wait_for_result(sc_time&) {
    while (fifo_empty() && line_active_)
        if (!wait_before_deadline(strobe_event_ | line_end_event_)) return;
}

void PinTransactor::wait_for_idle(sc_time&) {
    while (line_active_)
        if (!wait_before_deadline(line_end_event_)) return;
}

void PinTransactor::on_strobe(const Strobe& strobe) {
    const int w = config().arith.width;
    push_result({ref::wrap_signed(strobe.code[0], w), ref::wrap_signed(strobe.code[1], w),
                 ref::wrap_signed(strobe.code[2], w)});
    strobe_event_.notify();
}

void PinTransactor::on_busy_fall() {
    line_active_ = false;
    line_end_event_.notify();
}

}  // namespace normgen::tb
