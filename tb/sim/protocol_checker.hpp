#pragma once
// Checks how the external unit uses the device's inputs against busy (35): loads on 27-30 while
// busy, 30 held low during a run, Start (31) with no load since the last line, the clock on 32
// stopping mid-line, overlapping write strobes and reset (33) mid-line (docs/misuse.md).
#include "sim/error_log.hpp"
#include <normgen/pin/pin_bundle.hpp>

namespace normgen::tb {

// Reads 27-33 and 35 of its pin::ObserverPorts.
class ProtocolChecker : public sc_core::sc_module, public pin::ObserverPorts {
public:
    ProtocolChecker(sc_core::sc_module_name name, sc_core::sc_time clock_period);

    const ErrorLog& errors() const { return errors_; }

private:
    void on_write_strobe();
    void on_load();
    void on_start();
    void on_clock();
    void on_reset();
    void on_busy();
    void watch_clock();
    std::string now() const;

    sc_core::sc_time clock_limit_;  // 1.5 nominal periods without a rising edge on 32: stopped
    sc_core::sc_time last_clock_edge_;
    bool loaded_ = false;           // a load on 30 since the last Start or reset
    bool held_low_reported_ = false, stop_reported_ = false;
    ErrorLog errors_{"protocol"};
};

}  // namespace normgen::tb
