#pragma once
// The TLM-to-pin transactor: the register map of model/tlm behind the same socket, but the
// device behind it is the pin-level model (pin::NormalsDevice) on its own clock (pin 32,
// tb::ClockSource). START drives the Fig. 5 loads (27-30) and the Start pulse (31), RESET the
// pulse on 33; a tb::StrobeMonitor collects every normal strobed on 34 into the result FIFO;
// STATUS.BUSY is pin 35. b_transport synchronises (waits out the initiator's delay) before it
// looks at the pins, and waits on the pins where the register map says an access stalls. Its
// own coverage monitor samples covergroup `tlm` from every access, whoever the initiator.
#include "coverage/tlm_monitor.hpp"
#include "sim/clock_source.hpp"
#include <normgen/pin/device.hpp>
#include <normgen/tlm/line_timing.hpp>
#include "sim/pin_sequence.hpp"
#include <normgen/tlm/register_target.hpp>
#include "sim/strobe_monitor.hpp"

namespace normgen::tb {

// Drives the device's inputs through its own pin::DriverPorts, so tb::load_line drives them as
// LineDriver's.
class PinTransactor : public tlm_model::RegisterTarget, public StrobeListener, public pin::DriverPorts {
public:
    PinTransactor(sc_core::sc_module_name name, const DeviceConfig& config, sc_core::sc_time clock_period,
                  const tlm_model::SequenceTiming& timing = {}, std::uint64_t fifo_depth = 0);

    const pin::NormalsDevice& device() const { return device_; }

private:
    void synchronise(sc_core::sc_time& delay) override;
    bool busy_pin() const override { return pins_.pin_35_busy.read(); }
    bool line_active() const override { return line_active_; }
    tlm::tlm_response_status start_line(const ref::LineSetup& line, sc_core::sc_time& delay) override;
    void reset_device(sc_core::sc_time& delay) override;
    void wait_for_result(sc_core::sc_time& delay) override;
    void wait_for_idle(sc_core::sc_time& delay) override;
    bool timed_out() const override { return timed_out_; }

    void on_strobe(const Strobe& strobe) override;
    void on_busy_fall();
    // Waits for `events` until the line's deadline; false (and the timeout bit) if it passed.
    template <typename Events>
    bool wait_before_deadline(const Events& events);

    pin::PinBundle pins_;  // net_pin_16_x_n0 ...: the transactor's own ports have the pins' names
    pin::NormalsDevice device_;
    ClockSource clock_;
    StrobeMonitor monitor_;
    tlm_model::ClockTimeline timeline_;
    tlm_model::SequenceTiming sequence_;
    DriverTiming timing_;
    bool line_active_ = false, timed_out_ = false;
    sc_core::sc_time deadline_;
    sc_core::sc_event strobe_event_, line_end_event_;
    coverage::TlmMonitor coverage_{*this};
};

}  // namespace normgen::tb
