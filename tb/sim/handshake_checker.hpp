#pragma once
// Checks the handshake on outputs 34/35 against Start (31) and reset (33), counts the strobes of
// each line against what the variant's counter gives, and measures the handshake figures.
#include <optional>

#include "sim/error_log.hpp"
#include "sim/line_job.hpp"
#include <normgen/pin/pin_bundle.hpp>

namespace normgen::tb {

// min / max of one measured interval over the run.
struct TimeRange {
    std::optional<sc_core::sc_time> min, max;
    long long samples = 0;
    void add(const sc_core::sc_time& t);
    std::string to_string() const;
};

struct HandshakeFigures {
    TimeRange start_to_busy;        // Start pulse begins -> 35 rises
    TimeRange strobe_period;        // rising edge to rising edge of 34 within a line
    TimeRange strobe_width;         // 34 high time
    TimeRange last_strobe_to_idle;  // last rising edge of 34 -> 35 falls
    std::vector<long long> strobes_per_line;
};

// Reads 31 and 33-35 of its pin::ObserverPorts.
class HandshakeChecker : public sc_core::sc_module, public pin::ObserverPorts, public LineListener {
public:
    explicit HandshakeChecker(sc_core::sc_module_name name);

    void begin_line(const LineJob& job) override;
    void end_line(LineEnd how) override;

    const HandshakeFigures& figures() const { return figures_; }
    const ErrorLog& errors() const { return errors_; }

private:
    void on_start();
    void on_reset_release();
    void on_valid();
    void on_busy();
    void sample_pins();  // the functional coverage of (34, 35)

    std::optional<LineJob> job_;
    bool start_seen_ = false;
    long long strobes_ = 0;
    sc_core::sc_time start_time_, last_strobe_, strobe_rise_;
    bool strobe_in_line_ = false;
    int pins_34_35_ = 0;  // 2 * 34 + 35 as last sampled
    long long lines_begun_ = 0;
    bool reset_since_line_ = false;
    HandshakeFigures figures_;
    ErrorLog errors_{"handshake"};
};

}  // namespace normgen::tb
