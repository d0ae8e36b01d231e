#pragma once
// `normgen run`'s options: the shared device, line, set-up and report options and run's own, each
// declared once in options.cpp and bound to a slot of RunOptions (app/run/request reads them).
#include <optional>
#include <string>

#include "app/common/command_line.hpp"
#include "app/common/device_options.hpp"

namespace normgen::tb {

struct RunOptions {
    DeviceOptions device;
    LineOptions line;
    SetupOptions setup;
    ReportOptions report;
    std::optional<double> clock_ns;
    std::optional<long long> repeat;
    std::optional<std::string> lines, vcd, gtkw_view, csv;
    std::optional<std::string> misuse;
    std::optional<long long> misuse_after, stop_cycles, reset_after;
    std::optional<std::string> delays, delay, timing_limits;
    std::optional<std::string> model;
    std::optional<double> quantum_ns;
    std::optional<std::string> coverage;
};

}  // namespace normgen::tb

namespace normgen::cli {

extern const IntegerOption repeat_option, misuse_after_option, reset_after_option;
extern const TextOption gtkw_view_option, delays_option, model_option;

void add_run_options(Command& c, tb::RunOptions& o);

}  // namespace normgen::cli
