#pragma once
// The pin-level device and the Verilated one side by side on the same input nets: the pin-level
// testbench (its driver, scoreboard and checkers) drives both, and each side's 34/35 edges and
// strobed codes are recorded for comparison.
#include <memory>
#include <string>
#include <vector>

#include "sim/testbench.hpp"
#include <normgen/rtl/verilated_device.hpp>

namespace normgen::test {

// Every edge of 34 and 35 with its time, and the codes on 24-26 at each rise of 34.
class PinTrace : public sc_core::sc_module {
public:
    pin::WireIn valid, busy;
    pin::BusIn x, y, z;
    std::vector<std::string> events;

    explicit PinTrace(sc_core::sc_module_name name);

private:
    void on_valid();
    void on_busy();
};

struct LockStep {
    LockStep(const DeviceConfig& pin_config, const DeviceConfig& rtl_config, const std::vector<tb::LineJob>& jobs);

    std::unique_ptr<tb::Testbench> bench;  // the pin-level device in the slot
    rtl::VerilatedDevice rtl;
    pin::PinBundle rtl_pins;  // the rtl device's outputs (its inputs are the testbench's nets)
    PinTrace pin_trace, rtl_trace;
    tb::RunResult result;
};

// "" when both traces are equal, else where they first differ.
std::string first_difference(const std::vector<std::string>& pin, const std::vector<std::string>& rtl);

}  // namespace normgen::test
