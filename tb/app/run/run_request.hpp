#pragma once
// What `normgen run` asks of a model, as a library user would: the device, the lines (with at
// most one protocol misuse), the clock, and for the pin-level model its delays and timing checks.
#include <systemc>

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <normgen/pin/delay_profile.hpp>
#include <normgen/ref/device_config.hpp>
#include "sim/line_job.hpp"
#include "sim/timing_limits.hpp"

namespace normgen::tb {

// The model a run goes through; a new kind is one more case in run_model(). rtl: the generated
// Verilog, Verilated, in the pin-level testbench's device slot (zero delays, docs/rtl.md).
enum class RunModel { pin, tlm, rtl };

struct RunRequest {
    RunModel model = RunModel::pin;
    DeviceConfig config;
    // The lines in order. The TLM model takes a reset_mid_line job as a line cut by RESET and
    // refuses every other misuse (it has no pins to misuse).
    std::vector<LineJob> jobs;
    int misused_line = -1;  // index in jobs of the misused line, or -1
    bool show_line_after_misuse = false;  // show the clean line after the misused one (--reset-after)
    double clock_ns = 100;
    // --model pin (and rtl, at zero delays)
    pin::DelayProfile delays;
    std::optional<TimingLimits> timing_limits;
    std::ostream* vcd = nullptr;  // the VCD into this stream (its owner checks the writes); null: none
    // --model tlm
    std::optional<sc_core::sc_time> quantum;  // the initiator decoupled with this global quantum

    sc_core::sc_time clock_period() const { return sc_core::sc_time(clock_ns, sc_core::SC_NS); }
};

}  // namespace normgen::tb
