#pragma once
// The pin-level testbench: the device, its pins as signals, the clock on 32, the Fig. 5 driver,
// the 34-strobe monitor, the scoreboard, the handshake and protocol checkers, and optionally a VCD.
#include <memory>
#include <string>

#include "clock_source.hpp"
#include "device.hpp"
#include "handshake_checker.hpp"
#include "line_driver.hpp"
#include "protocol_checker.hpp"
#include "scoreboard.hpp"
#include "strobe_monitor.hpp"
#include "timing_checker.hpp"

namespace normgen::tb {

struct TestbenchOptions {
    DeviceConfig config;
    sc_core::sc_time clock_period = sc_core::sc_time(100, sc_core::SC_NS);
    DriverTiming timing;
    pin::DelayProfile delays;
    std::string vcd_path;        // empty: no VCD
    bool keep_records = true;    // per-pixel records for CSV / print (off for long benchmarks)
    Scoreboard::RowFilter keep_rows;  // with keep_records: the lines that keep their rows (empty: all);
                                      // the others are summarised (LineRecord::summarised)
    std::optional<TimingLimits> timing_checks;  // set: run the timing checker with these limits
};

struct RunResult {
    long long errors = 0;        // every checker's findings; 0 means every check held
    bool finished = false;       // the driver got through every line
    sc_core::sc_time end_time;
};

class Testbench : public sc_core::sc_module {
public:
    Testbench(sc_core::sc_module_name name, const TestbenchOptions& options);
    ~Testbench() override;

    void add_line(const LineJob& job);
    // Elaborates and simulates every line added; call once per process (SystemC elaborates once).
    RunResult run();

    const pin::NormalsDevice& device() const { return device_; }
    const Scoreboard& scoreboard() const { return scoreboard_; }
    const HandshakeChecker& checker() const { return checker_; }
    const ProtocolChecker& protocol_checker() const { return protocol_checker_; }
    const LineDriver& driver() const { return driver_; }
    const TimingChecker* timing_checker() const { return timing_checker_.get(); }
    ClockSource& clock() { return clock_; }

private:
    void start_of_simulation() override;

    TestbenchOptions options_;
    pin::Bus pin_16_x_n0, pin_17_x_n1, pin_18_y_n0, pin_19_y_n1, pin_20_z_n0, pin_21_z_n1, pin_22_cos, pin_23_count;
    pin::Bus pin_24_x, pin_25_y, pin_26_z;
    pin::Wire pin_27_write_n0, pin_28_write_n1, pin_29_write_cos, pin_30_load_n, pin_31_start_n, pin_32_clock,
        pin_33_reset_n, pin_34_valid, pin_35_busy;
    pin::NormalsDevice device_;
    ClockSource clock_;
    LineDriver driver_;
    StrobeMonitor monitor_;
    HandshakeChecker checker_;
    ProtocolChecker protocol_checker_;
    Scoreboard scoreboard_;
    std::unique_ptr<TimingChecker> timing_checker_;
    sc_core::sc_trace_file* vcd_ = nullptr;
    long long budget_cycles_ = 16;
};

}  // namespace normgen::tb
