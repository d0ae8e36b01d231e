#pragma once
// Timing checks on the pin-level device (docs/timing.md): set-up / hold windows around every
// write edge of registers 13, 46, 49, flip-flop 41 and counter 14, and around the strobe on 34
// (pins 24-26 must be settled); pulses narrower than a limit on 34, 35, 36, 37; the handshake
// figures against the limits Fig. 5 implies; and the outcome of the race of open point 10.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "device.hpp"
#include "device_trace.hpp"
#include "error_log.hpp"
#include "handshake_checker.hpp"
#include "timing_paths.hpp"

namespace normgen::tb {

struct TimingLimits {
    // Data must not change within `setup` before an edge nor `hold` after it. A change at the
    // same instant as the edge and not in a later delta cycle is always a race (zero-margin set-up).
    sc_core::sc_time setup = sc_core::SC_ZERO_TIME;
    sc_core::sc_time hold = sc_core::SC_ZERO_TIME;
    // Pulses on 34-37 narrower than this are glitches; zero-width (delta) pulses always are.
    sc_core::sc_time min_pulse = sc_core::SC_ZERO_TIME;

    // The cycle view checks only same-instant races; with delays, the 74LS174 / 74LS74 figures.
    static TimingLimits for_zero_delay() { return {}; }
    static TimingLimits for_ttl() {
        using sc_core::SC_NS;
        // 74LS174: set-up 20 ns, hold 5 ns, clock pulse width 20 ns (74LS193 count pulse 20 ns).
        return {sc_core::sc_time(20, SC_NS), sc_core::sc_time(5, SC_NS), sc_core::sc_time(20, SC_NS)};
    }
};

struct TimingViolation {
    std::string kind;       // "setup", "hold", "race", "glitch"
    std::string where;      // the edge's owner, e.g. "slice_x.register_4.register_49"
    std::string signal;     // the data signal that moved, or the glitching wire
    sc_core::sc_time edge_time, change_time;
    std::string message() const;
};
using ViolationSink = std::function<void(const TimingViolation&)>;

// One observed signal: its name and the interface whose default event fires on each change.
struct WatchedSignal {
    std::string name;
    const sc_core::sc_interface* signal;
};

// Set-up / hold of `data` around the rising edges of `edge`. Spawns its own processes, so it
// can be built on any signals during elaboration (the device's or a test harness's).
class WindowCheck {
public:
    WindowCheck(std::string where, const sc_core::sc_signal_in_if<bool>& edge, std::vector<WatchedSignal> data,
                const TimingLimits& limits, ViolationSink sink);
    long long edges() const { return edges_; }

private:
    void on_edge();
    void on_data(std::size_t index);
    void report(const char* kind, std::size_t index, const sc_core::sc_time& change_time);

    std::string where_;
    std::vector<WatchedSignal> data_;
    TimingLimits limits_;
    ViolationSink sink_;
    long long edges_ = 0;
    std::optional<sc_core::sc_time> edge_time_;
    sc_dt::uint64 edge_delta_ = 0;
    struct Change {
        sc_core::sc_time time;
        std::size_t index;
    };
    std::optional<Change> last_change_;
};

// Pulses on `wire` narrower than `min_pulse` (zero-width pulses always).
class PulseCheck {
public:
    PulseCheck(std::string name, const sc_core::sc_signal_in_if<bool>& wire, sc_core::sc_time min_pulse,
               ViolationSink sink);

private:
    void on_change();
    std::string name_;
    const sc_core::sc_signal_in_if<bool>& wire_;
    sc_core::sc_time min_pulse_;
    ViolationSink sink_;
    std::optional<sc_core::sc_time> last_change_;
};

// What register 46 / 49 held after the write edge on which 35 fell (open point 10).
enum class Op10Outcome { feedback, pin_data, indistinguishable, neither };
const char* to_string(Op10Outcome outcome);

struct Op10Capture {
    std::string register_name;          // "slice_x.register_4.register_49"
    int figure_register = 0;            // 46 (Fig. 3) or 49 (Fig. 4)
    sc_core::sc_time edge_time;
    Op10Outcome outcome = Op10Outcome::neither;
    std::optional<sc_core::sc_time> mux_change;  // first change of the mux output after 35 fell
    bool by_reset = false;              // 35 fell because of a reset pulse on 33, not a clock edge
    // Mux change minus write edge in ns: > 0 the write came first (it kept the old selection).
    std::optional<double> mux_skew_ns() const;
};

struct TimingRecord {
    std::vector<sc_core::sc_time> strobe_rises, strobe_falls, busy_rises, busy_falls;
    TimeRange strobe_width;             // 34 high time, strobes cut short by a reset on 33 left out
    TimeRange ready_to_load;            // 35 falls -> next write edge on 27
    long long checked_edges = 0;        // write / count / strobe edges seen by the window checks
};

class TimingChecker : public sc_core::sc_module {
public:
    // `device` null (a device without inner nets, --model rtl): the pins' checks only.
    TimingChecker(sc_core::sc_module_name name, const pin::NormalsDevice* device, const pin::DevicePins& pins,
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
