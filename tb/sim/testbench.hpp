#pragma once
// The pin-level testbench: a device in its slot (the pin-level model or the Verilated RTL), its
// pins as one PinBundle, the clock on 32, the Fig. 5 driver, the 34-strobe monitor, the scoreboard,
// the handshake, protocol and timing checkers, and optionally a VCD.
#include <fstream>
#include <memory>
#include <string>

#include "sim/clock_source.hpp"
#include <normgen/pin/device.hpp>
#include "sim/handshake_checker.hpp"
#include "sim/line_driver.hpp"
#include "sim/protocol_checker.hpp"
#include "sim/scoreboard.hpp"
#include "sim/simulated_model.hpp"
#include "sim/strobe_monitor.hpp"
#include "sim/timing_checker.hpp"
#include "trace/vcd_writer.hpp"
#include <normgen/rtl/verilated_device.hpp>

namespace normgen::tb {

struct TestbenchOptions {
    DeviceConfig config;
    Model model = Model::pin;  // the device slot: pin, or rtl (zero delays only)
    sc_core::sc_time clock_period = sc_core::sc_time(100, sc_core::SC_NS);
    DriverTiming timing;
    pin::DelayProfile delays;
    std::string vcd_path;        // the VCD into this file (".vcd" appended if missing); or
    std::ostream* vcd_stream = nullptr;  // into this stream, whose owner checks the writes; neither: no VCD
    bool vcd_decimal_copies = true;  // beside every fixed-point bus its decimal copy (trace/bus_format.hpp)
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

    // The pin-level device; std::logic_error with the rtl model in the slot.
    const pin::NormalsDevice& device() const;
    const rtl::VerilatedDevice* rtl_device() const { return rtl_device_.get(); }
    const pin::PinBundle& pins() const { return pins_; }
    const Scoreboard& scoreboard() const { return scoreboard_; }
    std::vector<ref::LineRecord> take_records() { return scoreboard_.take_records(); }  // after run()
    const HandshakeChecker& checker() const { return checker_; }
    const ProtocolChecker& protocol_checker() const { return protocol_checker_; }
    const LineDriver& driver() const { return driver_; }
    const TimingChecker* timing_checker() const { return timing_checker_.get(); }
    ClockSource& clock() { return clock_; }

private:
    void start_of_simulation() override;
    std::string vcd_file_path() const;

    TestbenchOptions options_;
    pin::PinBundle pins_;
    std::unique_ptr<pin::NormalsDevice> pin_device_;      // one of the two is the device
    std::unique_ptr<rtl::VerilatedDevice> rtl_device_;
    ClockSource clock_;
    LineDriver driver_;
    StrobeMonitor monitor_;
    HandshakeChecker checker_;
    ProtocolChecker protocol_checker_;
    Scoreboard scoreboard_;
    std::unique_ptr<TimingChecker> timing_checker_;
    std::unique_ptr<std::ofstream> vcd_file_;  // with vcd_path
    std::unique_ptr<trace::VcdWriter> vcd_;
    long long budget_cycles_ = 16;
};

}  // namespace normgen::tb
