#pragma once
// Timing checks on the pin-level device (docs/timing.md): set-up / hold windows around every
// write edge of registers 13, 46, 49, flip-flop 41 and counter 14, and around the strobe on 34
// (pins 24-26 must be settled); pulses narrower than a limit on 34, 35, 36, 37; the handshake
// figures against the limits Fig. 5 implies; and the outcome of the race of open point 10.
#include <optional>
#include <string>
#include <vector>

#include <normgen/pin/device.hpp>
#include <normgen/pin/device_trace.hpp>
#include "sim/edge_checks.hpp"
#include "sim/error_log.hpp"
#include "sim/handshake_checker.hpp"
#include "sim/op10_capture.hpp"
#include "sim/timing_limits.hpp"
#include "sim/timing_paths.hpp"

namespace normgen::tb {

struct TimingRecord {
    std::vector<sc_core::sc_time> strobe_rises, strobe_falls, busy_rises, busy_falls;
    TimeRange strobe_width;             // 34 high time, strobes cut short by a reset on 33 left out
    TimeRange ready_to_load;            // 35 falls -> next write edge on 27
    long long checked_edges = 0;        // write / count / strobe edges seen by the window checks
};

class TimingChecker : public sc_core::sc_module {
public:
    // `device` null (a device without inner nets, --model rtl): the pins' checks only.
    TimingChecker(sc_core::sc_module_name name, const pin::NormalsDevice* device, const pin::PinBundle& pins,
                  const TimingLimits& limits, const pin::DelayProfile& delays, sc_core::sc_time clock_period,
                  const HandshakeChecker& handshake);
    ~TimingChecker() override;

    // Classifies the last clock period and checks the handshake figures; call once after sc_start.
    void finish();

    const TimingLimits& limits() const { return limits_; }
    const TimingRecord& record() const;
    const std::vector<Op10Capture>& op10() const { return op10_; }
    bool watches_registers() const { return !registers_.empty(); }  // false without the device's inner nets
    const std::vector<TimingPath>& paths() const { return paths_; }
    // Every window and pulse finding as detected, before the OP10 classification.
    const std::vector<TimingViolation>& findings() const { return findings_; }
    const ErrorLog& errors() const { return errors_; }

private:
    struct RegisterWatch;
    void add_window(const std::string& where, const sc_core::sc_signal_in_if<bool>& edge,
                    std::vector<WatchedSignal> data, const RegisterWatch* op10_candidate = nullptr);
    void add_register(const std::string& where, const pin::TwoInputRegister& r, int figure_register, int width);
    void on_clock_fall();
    void on_busy();
    void on_strobe();
    void on_strobe_end();
    void on_load_write();
    void finish_clock_edge();
    void check_handshake_limits();

    TimingLimits limits_;
    sc_core::sc_time period_;
    const HandshakeChecker& handshake_;
    const sc_core::sc_signal_in_if<bool>& busy_;
    std::vector<std::unique_ptr<WindowCheck>> windows_;
    std::vector<std::unique_ptr<PulseCheck>> pulses_;
    std::vector<std::unique_ptr<RegisterWatch>> registers_;
    long long clock_index_ = 0;                 // falling edges of 32 so far
    std::optional<long long> busy_fell_index_;  // the clock period in which 35 last fell
    sc_core::sc_time busy_fell_time_;
    bool busy_fell_by_reset_ = false;
    const sc_core::sc_signal_in_if<bool>& reset_n_;
    std::optional<sc_core::sc_time> ready_since_;
    struct Pending {
        const RegisterWatch* reg;
        TimingViolation violation;
    };
    std::vector<Pending> pending_;  // register findings of this clock period, classified at its end
    std::vector<Op10Capture> op10_;
    std::vector<TimingPath> paths_;
    std::vector<TimingViolation> findings_;
    mutable TimingRecord record_;
    bool finished_ = false;
    ErrorLog errors_{"timing"};
};

}  // namespace normgen::tb
