#include "sim/timing_checker.hpp"

#include <cmath>

#include <normgen/ref/fixed_point.hpp>
#include "coverage/timing.hpp"

namespace normgen::tb {

using sc_core::sc_time;
using sc_core::sc_time_stamp;

// One register 46 / 49: its write edges in the current clock period (the race edge and any
// loads that follow), and the first change of its multiplexer output after 35 fell.
struct TimingChecker::RegisterWatch {
    std::string name;
    int figure_register;
    int width;
    const pin::TwoInputRegister& reg;
    struct Edge {
        sc_time time;
        pin::bus_t data_1, data_2, stored;
    };
    std::vector<Edge> edges;
    // The last edge until the register has stored (one delta later): a clock fall in between
    // must not lose it, so it joins `edges` only when complete.
    std::optional<Edge> storing;
    std::optional<sc_time> mux_change;
    sc_core::sc_event stored_ready;

    // The write edge the 35 fall caused: the one nearest to it in this clock period.
    const Edge* nearest(const sc_time& t) const {
        const Edge* best = nullptr;
        for (const Edge& e : edges) {
            const sc_time d = e.time > t ? e.time - t : t - e.time;
            if (!best || d < (best->time > t ? best->time - t : t - best->time)) best = &e;
        }
        return best;
    }
};

TimingChecker::TimingChecker(sc_core::sc_module_name name, const pin::NormalsDevice* device, const pin::PinBundle& pins,
                             const TimingLimits& limits, const pin::DelayProfile& delays, sc_time clock_period,
                             const HandshakeChecker& handshake)
    : sc_module(name),
      limits_(limits),
      period_(clock_period),
      handshake_(handshake),
      busy_(pins.pin_35_busy),
      reset_n_(pins.pin_33_reset_n),
      paths_(clocked_paths(delays, clock_period, limits.setup)) {
    const char* axes[3] = {"x", "y", "z"};
    for (int i = 0; device && i < 3; ++i) {
        const pin::Slice& s = device->slice(i);
        const int width = device->config().arith.width;
        const std::string scope = std::string("slice_") + axes[i] + ".register_";
        add_register(scope + std::to_string(s.numbers.register_prev) + ".register_46", s.register_prev(), 46, width);
        add_register(scope + std::to_string(s.numbers.register_cur) + ".register_49", s.register_cur(), 49, width);
    }
    add_window("register_13", pins.pin_29_write_cos, {{"pin_22_cos", &pins.pin_22_cos}});
    if (device) add_window("counter_14 count (net_36)", device->net_36(), {{"pin_30_load_n", &pins.pin_30_load_n}});
    add_window("counter_14 load (pin_30 release)", pins.pin_30_load_n, {{"pin_23_count", &pins.pin_23_count}});
    if (device) {
        const pin::ControlUnit& cu = device->control_unit_15();
        add_window("control_unit_15.dff_41", cu.inverter_40_output(), {{"dff_39.q", &cu.flip_flop_39_q()}});
    }
    add_window("pin_34 strobe", pins.pin_34_valid,
               {{"pin_24_x", &pins.pin_24_x}, {"pin_25_y", &pins.pin_25_y}, {"pin_26_z", &pins.pin_26_z}});

    const auto glitch = [this](const TimingViolation& v) {
        findings_.push_back(v);
        errors_.error("glitch", v.message());
    };
    pulses_.push_back(std::make_unique<PulseCheck>("pin_34_valid", pins.pin_34_valid, limits_.min_pulse, glitch));
    pulses_.push_back(std::make_unique<PulseCheck>("pin_35_busy", pins.pin_35_busy, limits_.min_pulse, glitch));
    if (device) {
        pulses_.push_back(std::make_unique<PulseCheck>("net_36", device->net_36(), limits_.min_pulse, glitch));
        pulses_.push_back(std::make_unique<PulseCheck>("net_37", device->net_37(), limits_.min_pulse, glitch));
    }

    spawn_watcher([this] { on_clock_fall(); }, pins.pin_32_clock.negedge_event(), "clock_fall");
    spawn_watcher([this] { on_busy(); }, pins.pin_35_busy.value_changed_event(), "busy");
    spawn_watcher([this] { on_strobe(); }, pins.pin_34_valid.posedge_event(), "strobe");
    spawn_watcher([this] { on_strobe_end(); }, pins.pin_34_valid.negedge_event(), "strobe_end");
    spawn_watcher([this] { on_load_write(); }, pins.pin_27_write_n0.posedge_event(), "load_write");
}

void TimingChecker::add_window(const std::string& where, const sc_core::sc_signal_in_if<bool>& edge,
                               std::vector<WatchedSignal> data, const RegisterWatch* op10_candidate) {
    ViolationSink sink;
    if (op10_candidate)  // classified once the clock period is over: was it the edge on which 35 fell?
        sink = [this, op10_candidate](const TimingViolation& v) {
            findings_.push_back(v);
            pending_.push_back({op10_candidate, v});
        };
    else
        sink = [this](const TimingViolation& v) {
            findings_.push_back(v);
            errors_.error(v.kind, v.message());
        };
    windows_.push_back(std::make_unique<WindowCheck>(where, edge, std::move(data), limits_, std::move(sink)));
}

void TimingChecker::add_register(const std::string& where, const pin::TwoInputRegister& r, int figure_register,
                                 int width) {
    registers_.push_back(
        std::unique_ptr<RegisterWatch>(new RegisterWatch{where, figure_register, width, r, {}, {}, {}, {}}));
    RegisterWatch& w = *registers_.back();
    add_window(where, r.write_strobe(), {{figure_register == 46 ? "mux_44.out" : "mux_47.out", &r.mux_output()}}, &w);
    spawn_watcher(
        [&w] {
            w.storing = RegisterWatch::Edge{sc_time_stamp(), w.reg.data_1.read(), w.reg.data_2.read(), 0};
            w.stored_ready.notify(sc_core::SC_ZERO_TIME);  // the register stores in this delta cycle
        },
        r.write_strobe().posedge_event(), "register_edge");
    spawn_watcher(
        [&w] {
            if (!w.storing) return;
            w.storing->stored = w.reg.storage().stored();
            w.edges.push_back(*w.storing);
            w.storing.reset();
        },
        w.stored_ready, "register_stored");
    spawn_watcher(
        [this, &w] {
            if (busy_fell_index_ == clock_index_ && !w.mux_change) w.mux_change = sc_time_stamp();
        },
        r.mux_output().value_changed_event(), "register_mux");
}

void TimingChecker::finish_clock_edge() {
    const bool busy_fell = busy_fell_index_ == clock_index_;
    for (const Pending& p : pending_) {
        const RegisterWatch::Edge* race_edge = busy_fell ? p.reg->nearest(busy_fell_time_) : nullptr;
        if (race_edge && race_edge->time == p.violation.edge_time)
            errors_.note("op10-race");  // expected on every line: summarised by the OP10 report
        else errors_.error(p.violation.kind, p.violation.message());
    }
    pending_.clear();
    for (const auto& w : registers_) {
        const RegisterWatch::Edge* e = busy_fell ? w->nearest(busy_fell_time_) : nullptr;
        if (e) {
            const pin::bus_t stored = ref::wrap_signed(e->stored, w->width);
            const pin::bus_t feedback = ref::wrap_signed(e->data_2, w->width);
            const pin::bus_t pin = ref::wrap_signed(e->data_1, w->width);
            Op10Outcome outcome = Op10Outcome::neither;
            if (feedback == pin && stored == pin) outcome = Op10Outcome::indistinguishable;
            else if (stored == feedback) outcome = Op10Outcome::feedback;
            else if (stored == pin) outcome = Op10Outcome::pin_data;
            op10_.push_back({w->name, w->figure_register, e->time, outcome, w->mux_change, busy_fell_by_reset_});
            coverage::sample_op10(w->figure_register, static_cast<int>(outcome), busy_fell_by_reset_);
        }
        w->edges.clear();
    }
}

void TimingChecker::on_clock_fall() {
    finish_clock_edge();
    ++clock_index_;
}

void TimingChecker::on_busy() {
    const sc_time now = sc_time_stamp();
    if (busy_.read()) {
        record_.busy_rises.push_back(now);
        ready_since_.reset();
        return;
    }
    record_.busy_falls.push_back(now);
    busy_fell_index_ = clock_index_;
    busy_fell_time_ = now;
    busy_fell_by_reset_ = !reset_n_.read();
    for (const auto& w : registers_) w->mux_change.reset();
    ready_since_ = now;
}

void TimingChecker::on_strobe() { record_.strobe_rises.push_back(sc_time_stamp()); }

void TimingChecker::on_strobe_end() {
    record_.strobe_falls.push_back(sc_time_stamp());
    if (reset_n_.read() && !record_.strobe_rises.empty())
        record_.strobe_width.add(sc_time_stamp() - record_.strobe_rises.back());
}

void TimingChecker::on_load_write() {
    if (!ready_since_) return;
    record_.ready_to_load.add(sc_time_stamp() - *ready_since_);
    ready_since_.reset();
}

void TimingChecker::check_handshake_limits() {
    const HandshakeFigures& f = handshake_.figures();
    const sc_time half = period_ / 2;  // as the clock source makes it
    // 34 = 35 AND 32 (AND 42): each strobe is one high phase of 32, one per clock period.
    if (f.strobe_period.samples && (*f.strobe_period.min != period_ || *f.strobe_period.max != period_))
        errors_.error("strobe-period", "strobe period on 34 is " + f.strobe_period.to_string() +
                                           ", the clock period is " + period_.to_string());
    const TimeRange& width = record_.strobe_width;
    if (width.samples && (*width.min != half || *width.max != half))
        errors_.error("strobe-width",
                      "strobe width on 34 is " + width.to_string() + ", the high phase of 32 is " + half.to_string());
    // Flip-flop 41 sets on the first falling edge of 32 after Start and clears on the first
    // falling edge after the borrow: both within a clock period of their cause plus the pulse.
    if (f.start_to_busy.samples && *f.start_to_busy.max > 2 * period_)
        errors_.error("start-late", "Start -> 35 rises took " + f.start_to_busy.to_string() +
                                        ", limit two clock periods (" + (2 * period_).to_string() + ")");
    if (f.last_strobe_to_idle.samples && *f.last_strobe_to_idle.max > period_)
        errors_.error("end-late", "last strobe -> 35 falls took " + f.last_strobe_to_idle.to_string() +
                                      ", limit one clock period (" + period_.to_string() + ")");
}

TimingChecker::~TimingChecker() = default;

void TimingChecker::finish() {
    if (finished_) return;
    finished_ = true;
    finish_clock_edge();
    check_handshake_limits();
    for (const TimingPath& p : paths_)
        if (p.slack_ns() < 0) errors_.error("path", describe(p));
}

const TimingRecord& TimingChecker::record() const {
    record_.checked_edges = 0;
    for (const auto& w : windows_) record_.checked_edges += w->edges();
    return record_;
}

}  // namespace normgen::tb
