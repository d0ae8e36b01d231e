#pragma once
// The user's external unit: the Fig. 5 sequence on the device's pins. Reset (33), then for each
// line: data on 16-23, low pulses on 27 (N(0)), 28 (N(1)), 29 (cos phi) and 30 (count), a low
// pulse on Start (31), and the normals taken from 24-26 at every rising edge of 34 until 35 falls.
#include <systemc>

#include <array>
#include <vector>

#include <normgen/pin/pin_bundle.hpp>
#include <normgen/ref/line_setup.hpp>

struct Fig5Driver : sc_core::sc_module, normgen::pin::DriverPorts {
    Fig5Driver(sc_core::sc_module_name name, std::vector<normgen::ref::LineSetup> lines);

    // The normals each line gave, in strobe order: X, Y, Z codes.
    const std::vector<std::vector<std::array<std::int64_t, 3>>>& received() const { return received_; }

private:
    void run();
    void on_pin_34();
    void low_pulse(sc_core::sc_out<bool>& pin);

    std::vector<normgen::ref::LineSetup> lines_;
    std::vector<std::vector<std::array<std::int64_t, 3>>> received_;
    static constexpr double step_ns = 50;  // set-up, pulse and hold of every write: the 74LS parts' margins
};
