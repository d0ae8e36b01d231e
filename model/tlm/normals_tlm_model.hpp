#pragma once
// The device of UA 18419 U at transaction level: a loosely-timed target whose b_transport never
// waits. A START computes the line's pin-level timeline (line_timing.hpp) and its normals
// (ref::ReferenceDatapath, the arithmetic the pin model's blocks use); every later access sees
// the pin events strictly before its own time sc_time_stamp() + delay, as a transactor that
// synchronises would. Reads that must wait for the device (RESULT with an empty FIFO, DONE)
// annotate the delay up to the 34 or 35 edge they wait for. Works under temporal decoupling.
#include <optional>

#include <normgen/tlm/line_timing.hpp>
#include <normgen/ref/reference_line.hpp>
#include <normgen/tlm/register_target.hpp>

namespace normgen::tlm_model {

class NormalsTlmModel : public RegisterTarget {
public:
    NormalsTlmModel(sc_core::sc_module_name name, const DeviceConfig& config, sc_core::sc_time clock_period,
                    const SequenceTiming& timing = {}, std::uint64_t fifo_depth = 0);

private:
    struct Line {
        LineTimes times;
        ref::ReferenceDatapath datapath;
        long long delivered = 0;  // strobes already in the FIFO
    };

    void synchronise(sc_core::sc_time& delay) override;
    void synchronise_debug() override;
    bool busy_pin() const override;
    bool line_active() const override { return line_.has_value(); }
    tlm::tlm_response_status start_line(const ref::LineSetup& line, sc_core::sc_time& delay) override;
    void reset_device(sc_core::sc_time& delay) override;
    void wait_for_result(sc_core::sc_time& delay) override;
    void wait_for_idle(sc_core::sc_time& delay) override;

    bool seen(sc_core::sc_time event) const { return event < now_ || event <= horizon_; }
    void advance_to(sc_core::sc_time t);
    long long strobes_seen(const LineTimes& times) const;  // the k with seen(times.strobe(k)), a prefix
    void stall_until(sc_core::sc_time event, sc_core::sc_time& delay);

    ClockTimeline clock_;
    SequenceTiming timing_;
    std::string unsupported_;
    std::optional<Line> line_;
    sc_core::sc_time now_;      // events before it have happened
    sc_core::sc_time horizon_;  // and those at or before it (a stall waited for them)
};

}  // namespace normgen::tlm_model
