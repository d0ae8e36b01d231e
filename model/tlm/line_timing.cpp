#include <normgen/tlm/line_timing.hpp>

#include <normgen/ref/fixed_point.hpp>

namespace normgen::tlm_model {

using sc_core::sc_time;

namespace {
sc_time times(sc_time t, long long k) { return sc_time::from_value(t.value() * static_cast<sc_time::value_type>(k)); }
}  // namespace

sc_time start_command_duration(const SequenceTiming& t) { return t.setup + times(t.pulse + t.hold, 5); }

sc_time reset_command_duration(const SequenceTiming& t) { return t.pulse + t.hold; }

// tb::ClockSource toggles every period / 2; sc_time's division rounds to the nearest resolution unit.
ClockTimeline::ClockTimeline(sc_time period) : half_(period / 2) {}

sc_time ClockTimeline::falling_edge_at_or_after(sc_time t) const {
    const sc_time::value_type cycle = 2 * half_.value();
    sc_time::value_type k = (t.value() + cycle - 1) / cycle;
    if (k < 1) k = 1;  // t = 0 is the clock's initial low level, not an edge
    return sc_time::from_value(k * cycle);
}

sc_time LineTimes::strobe(long long k) const { return first_strobe + times(strobe_period, k); }

long long strobes_for_count(std::uint64_t count, int counter_width) {
    return static_cast<long long>(count & ref::low_mask(counter_width)) + 1;
}

LineTimes line_times(sc_time start_request, const SequenceTiming& timing, StartEdge edge, const ClockTimeline& clock,
                     long long strobes) {
    LineTimes l;
    // The pulse on 31 falls after the four load pulses; flip-flop 39 takes its falling (patent
    // text, OP6) or its rising edge (7474, corrected).
    l.start_edge = start_request + timing.setup + times(timing.pulse + timing.hold, 4);
    if (edge == StartEdge::rising) l.start_edge += timing.pulse;
    // An edge of 31 coinciding with a falling clock edge still sets 41 on that edge: in the
    // zero-delay model 39's Q settles one delta before inverter 40's output reaches 41.
    l.busy_rise = clock.falling_edge_at_or_after(l.start_edge);
    l.first_strobe = l.busy_rise + clock.half();
    l.strobe_period = clock.cycle();
    l.strobes = strobes;
    l.busy_fall = l.busy_rise + times(clock.cycle(), strobes);
    return l;
}

}  // namespace normgen::tlm_model
