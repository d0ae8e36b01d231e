#pragma once
// A scripted device on the 20 pins, for testing the judges: a test thread plays both the external
// unit (loads, Start, reset) and the device (35, 34 and the codes on 24-26), so that each fault a
// judge exists for can be committed on purpose. The strobe monitor, the scoreboard and the
// handshake, protocol and (optionally) timing checkers are attached as tb::Testbench attaches
// them, the timing checker without inner nets (the pins' checks only). One run per process.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/clock_source.hpp"
#include "sim/handshake_checker.hpp"
#include "sim/protocol_checker.hpp"
#include <normgen/ref/reference_line.hpp>
#include "sim/scoreboard.hpp"
#include "sim/strobe_monitor.hpp"
#include "sim/timing_checker.hpp"

namespace normgen::test {

// One report a checker made through SystemC (ErrorLog), as the handler saw it.
struct Finding {
    sc_core::sc_severity severity;
    std::string type;     // "normgen/handshake"
    std::string message;  // "strobe-count: line of n=12 gave ..."
};

// Installs a report handler that records every normgen/* report (errors do not throw) and
// drops SystemC's own informational messages. Returns the list it fills.
std::vector<Finding>& capture_findings();
// The findings of `type` whose message starts with "kind:".
std::vector<Finding> findings_of(const std::string& type, const std::string& kind);

struct ScriptOptions {
    DeviceConfig config = DeviceConfig::preset("corrected");
    sc_core::sc_time period = sc_core::sc_time(100, sc_core::SC_NS);
    std::optional<tb::TimingLimits> timing;  // set: attach the timing checker with these limits
    pin::DelayProfile delays;                // the timing checker's path analysis only
};

class PinScript : public sc_core::sc_module {
public:
    using Script = std::function<void(PinScript&)>;
    PinScript(sc_core::sc_module_name name, const ScriptOptions& options, Script script);

    // The external unit's side: codes on 16-23, a low pulse on 27, 28, 29 and 30 (data set up and
    // held 50 ns around every rising edge), then a 30 ns low pulse on 31.
    void load(const ref::LineSetup& setup);
    void start();
    void low_pulse(pin::Wire& wire, sc_core::sc_time width);
    void reset_pulse();

    // The listeners' side, as tb::LineDriver tells them.
    void begin(const tb::LineJob& job);
    void end(tb::LineEnd how = tb::LineEnd::finished);

    // The device's side, as the corrected device does it: 35 rises at the first falling edge of
    // 32 after Start; each strobe puts its codes on 24-26 at a falling edge and is high for the
    // high phase of 32 that follows; 35 falls at the falling edge after the last strobe.
    void busy(bool level);
    void strobe(const std::array<ref::code_t, 3>& codes);
    void wait_fall();
    void wait_rise();
    // A whole line through load, begin, start, busy, strobes and end: `codes` are the strobes
    // (the reference line of `job`, changed by the test to inject a fault).
    void play_line(const tb::LineJob& job, const std::vector<std::array<ref::code_t, 3>>& codes);

    // The corrected device's strobes for `job`, from the reference arithmetic.
    std::vector<std::array<ref::code_t, 3>> reference_codes(const tb::LineJob& job) const;
    tb::LineJob job(ref::Vec3 na, ref::Vec3 nb, long long pixels) const;

    const ScriptOptions options;
    pin::PinBundle pins;
    tb::ClockSource clock;
    tb::StrobeMonitor monitor;
    tb::HandshakeChecker handshake;
    tb::ProtocolChecker protocol;
    tb::Scoreboard scoreboard;
    std::unique_ptr<tb::TimingChecker> timing;

private:
    void run();
    Script script_;
};

// Elaborates a PinScript, simulates `duration` (the script must be done by then) and finishes
// the timing checker. The bench is returned for its checkers' counts.
std::unique_ptr<PinScript> run_script(const ScriptOptions& options, PinScript::Script script,
                                      sc_core::sc_time duration = sc_core::sc_time(200, sc_core::SC_US));

}  // namespace normgen::test
