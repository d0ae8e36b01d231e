#pragma once
// Drives the Fig. 5 sequence on the device pins: the power-up reset pulse on 33, then per line
// the loads (data on 16-23, a low pulse on 27, 28, 29 whose rising edge writes, a low level on
// 30), the Start pulse on 31, and waiting for 35 to rise and fall. Data is set up before and
// held after every write edge.
#include <functional>
#include <vector>

#include "sim/clock_source.hpp"
#include "sim/error_log.hpp"
#include "sim/line_job.hpp"
#include "sim/pin_sequence.hpp"

namespace normgen::tb {

// Drives pins 16-23, 27-31 and 33 and watches 34 and 35 (its pin::DriverPorts).
class LineDriver : public sc_core::sc_module, public pin::DriverPorts {
public:
    LineDriver(sc_core::sc_module_name name, sc_core::sc_time clock_period, const DriverTiming& timing);

    void add_line(const LineJob& job) { jobs_.push_back(job); }
    void add_listener(LineListener& listener) { listeners_.push_back(&listener); }
    void set_clock(ClockSource& clock) { clock_ = &clock; }  // for the clock-stopped misuse
    bool finished() const { return finished_; }
    long long lines_done() const { return lines_done_; }
    const ErrorLog& errors() const { return errors_; }

private:
    void run();
    void idle_levels();
    void reset_pulse();
    void load(const LineJob& job);
    void low_pulse(pin::WireOut& pin);
    LineEnd await_end(const LineJob& job, long long busy_rises_before, long long strobes_before);
    bool await_strobes(long long count, long long strobes_before);
    void misuse_mid_line(const LineJob& job);
    void load_overlapping(const LineJob& job);
    bool recover();
    bool wait_until(const std::function<bool()>& done, sc_core::sc_time timeout, const sc_core::sc_event& change);
    void count_busy_rise() { ++busy_rises_; }
    void count_strobe() { ++strobes_; }
    bool wait_for(bool busy_level, sc_core::sc_time timeout);

    sc_core::sc_time period_;
    DriverTiming timing_;
    std::vector<LineJob> jobs_;
    std::vector<LineListener*> listeners_;
    ErrorLog errors_{"driver"};
    bool finished_ = false;
    long long lines_done_ = 0;
    long long busy_rises_ = 0, strobes_ = 0;
    ClockSource* clock_ = nullptr;
};

}  // namespace normgen::tb
