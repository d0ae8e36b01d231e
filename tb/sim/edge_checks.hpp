#pragma once
// The leaf timing checks on any signals (the device's or a test harness's): set-up / hold of data
// around an edge (WindowCheck) and pulses narrower than a limit (PulseCheck), each finding a
// TimingViolation handed to a sink.
#include <systemc>

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sim/timing_limits.hpp"

namespace normgen::tb {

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

// A checker's method process on `event` (a lambda, through sc_spawn), made during elaboration;
// not the blocks' pin::spawn_method, which takes a member function and costs no functor call.
void spawn_watcher(std::function<void()> body, const sc_core::sc_event& event, const char* name);

}  // namespace normgen::tb
