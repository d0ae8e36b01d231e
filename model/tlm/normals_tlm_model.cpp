#include <normgen/tlm/normals_tlm_model.hpp>

#include <algorithm>

#include <normgen/tlm/supported_config.hpp>

namespace normgen::tlm_model {

using sc_core::sc_time;
using sc_core::sc_time_stamp;

NormalsTlmModel::NormalsTlmModel(sc_core::sc_module_name name, const DeviceConfig& config, sc_time clock_period,
                                 const SequenceTiming& timing, std::uint64_t fifo_depth)
    : RegisterTarget(name, config, fifo_depth),
      clock_(clock_period),
      timing_(timing),
      unsupported_(unsupported_reason(config)) {
    if (!unsupported_.empty())
        SC_REPORT_WARNING("normgen/tlm", ("the TLM model cannot run this configuration: " + unsupported_).c_str());
}

void NormalsTlmModel::advance_to(sc_time t) {
    if (t > now_) now_ = t;  // a transaction older than the last one (several initiators) is taken as the last
    if (!line_) return;
    Line& l = *line_;
    const long long seen_strobes = strobes_seen(l.times);
    if (seen_strobes > l.delivered) {
        push_results(seen_strobes - l.delivered, [&l](long long k, auto&& consume) { l.datapath.run(k, consume); });
        l.delivered = seen_strobes;
    }
    if (seen(l.times.busy_fall)) line_.reset();
}

// How many of the line's strobes seen() holds for, in closed form: strobe k is at first + k P, and
// seen() is monotone in time, so they are a prefix: those before now_ and those at or before
// horizon_. Integer arithmetic on sc_time values, exactly as LineTimes::strobe computes them.
long long NormalsTlmModel::strobes_seen(const LineTimes& times) const {
    const sc_time::value_type first = times.first_strobe.value(), period = times.strobe_period.value();
    const sc_time::value_type now = now_.value(), horizon = horizon_.value();
    const sc_time::value_type before_now = now > first ? (now - first + period - 1) / period : 0;
    const sc_time::value_type up_to_horizon = horizon >= first ? (horizon - first) / period + 1 : 0;
    const sc_time::value_type seen = std::max(before_now, up_to_horizon);
    return seen < static_cast<sc_time::value_type>(times.strobes) ? static_cast<long long>(seen) : times.strobes;
}

void NormalsTlmModel::synchronise(sc_time& delay) { advance_to(sc_time_stamp() + delay); }

void NormalsTlmModel::synchronise_debug() { advance_to(sc_time_stamp()); }

bool NormalsTlmModel::busy_pin() const { return line_ && seen(line_->times.busy_rise); }

tlm::tlm_response_status NormalsTlmModel::start_line(const ref::LineSetup& inputs, sc_time& delay) {
    if (!unsupported_.empty()) {
        SC_REPORT_ERROR("normgen/tlm", ("START refused: " + unsupported_).c_str());
        return tlm::TLM_GENERIC_ERROR_RESPONSE;
    }
    const DeviceConfig& c = config();
    const LineTimes times = line_times(now_, timing_, c.variant.start_edge, clock_,
                                       strobes_for_count(static_cast<std::uint64_t>(inputs.counter), c.counter_width));
    line_.emplace(Line{times, ref::ReferenceDatapath(inputs, c.arith), 0});
    delay += start_command_duration(timing_);
    return tlm::TLM_OK_RESPONSE;
}

void NormalsTlmModel::reset_device(sc_time& delay) {
    line_.reset();  // 33 clears flip-flops 39 and 41 at once: nothing more is strobed
    delay += reset_command_duration(timing_);
}

void NormalsTlmModel::stall_until(sc_time event, sc_time& delay) {
    horizon_ = event;
    delay = event - sc_time_stamp();
    advance_to(event);
}

void NormalsTlmModel::wait_for_result(sc_time& delay) {
    if (!line_) return;  // no line: it is over, nothing to wait for
    const Line& l = *line_;
    stall_until(l.delivered < l.times.strobes ? l.times.strobe(l.delivered) : l.times.busy_fall, delay);
}

void NormalsTlmModel::wait_for_idle(sc_time& delay) {
    if (line_) stall_until(line_->times.busy_fall, delay);
}

}  // namespace normgen::tlm_model
