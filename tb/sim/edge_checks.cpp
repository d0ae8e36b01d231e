#include "sim/edge_checks.hpp"

namespace normgen::tb {

using sc_core::sc_time;
using sc_core::sc_time_stamp;

void spawn_watcher(std::function<void()> body, const sc_core::sc_event& event, const char* name) {
    sc_core::sc_spawn_options options;
    options.spawn_method();
    options.set_sensitivity(&event);
    options.dont_initialize();
    sc_core::sc_spawn(std::move(body), sc_core::sc_gen_unique_name(name), &options);
}

std::string TimingViolation::message() const {
    if (kind == "glitch")
        return signal + " pulse of " + (change_time - edge_time).to_string() + " ending at " + change_time.to_string();
    if (kind == "race")
        return where + ": " + signal + " changed at the same instant as the write edge at " + edge_time.to_string() +
               " (delta-cycle race)";
    const sc_time gap = kind == "setup" ? edge_time - change_time : change_time - edge_time;
    return where + ": " + signal + " changed " + gap.to_string() + (kind == "setup" ? " before" : " after") +
           " the edge at " + edge_time.to_string();
}

WindowCheck::WindowCheck(std::string where, const sc_core::sc_signal_in_if<bool>& edge, std::vector<WatchedSignal> data,
                         const TimingLimits& limits, ViolationSink sink)
    : where_(std::move(where)), data_(std::move(data)), limits_(limits), sink_(std::move(sink)) {
    spawn_watcher([this] { on_edge(); }, edge.posedge_event(), "window_edge");
    for (std::size_t i = 0; i < data_.size(); ++i)
        spawn_watcher([this, i] { on_data(i); }, data_[i].signal->default_event(), "window_data");
}

void WindowCheck::report(const char* kind, std::size_t index, const sc_time& change_time) {
    sink_({kind, where_, data_[index].name, *edge_time_, change_time});
}

// Power-up settling at 0 s (every process initialised at once) is not a clocked event.
void WindowCheck::on_edge() {
    const sc_time now = sc_time_stamp();
    if (now == sc_core::SC_ZERO_TIME) return;
    ++edges_;
    edge_time_ = now;
    edge_delta_ = sc_core::sc_delta_count();
    if (!last_change_) return;
    // Changes seen so far are at most in this delta cycle: at this instant, they are a race.
    if (last_change_->time == now) report("race", last_change_->index, now);
    else if (now - last_change_->time < limits_.setup) report("setup", last_change_->index, last_change_->time);
}

void WindowCheck::on_data(std::size_t index) {
    const sc_time now = sc_time_stamp();
    if (now == sc_core::SC_ZERO_TIME) return;
    last_change_ = Change{now, index};
    if (!edge_time_) return;
    if (now == *edge_time_ && sc_core::sc_delta_count() == edge_delta_) report("race", index, now);
    else if (now - *edge_time_ < limits_.hold) report("hold", index, now);
}

PulseCheck::PulseCheck(std::string name, const sc_core::sc_signal_in_if<bool>& wire, sc_time min_pulse,
                       ViolationSink sink)
    : name_(std::move(name)), wire_(wire), min_pulse_(min_pulse), sink_(std::move(sink)) {
    spawn_watcher([this] { on_change(); }, wire_.value_changed_event(), "pulse_check");
}

void PulseCheck::on_change() {
    const sc_time now = sc_time_stamp();
    if (now == sc_core::SC_ZERO_TIME) return;
    if (last_change_ && (now == *last_change_ || now - *last_change_ < min_pulse_))
        sink_({"glitch", name_, name_ + (wire_.read() ? " (low)" : " (high)"), *last_change_, now});
    last_change_ = now;
}

}  // namespace normgen::tb
