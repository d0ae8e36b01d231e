#pragma once
// `normgen run`'s options (its command.cpp declares them) as a run: the model, the device, the lines with
// at most one misuse, the clock and delays; the output files; the report's layout.
#include "app/common/option_values.hpp"
#include "report/run_report.hpp"
#include "app/run/run_request.hpp"
#include "app/run/session.hpp"

namespace normgen::tb {

struct RunCommand {
    RunRequest request;
    RunFiles files;
    report::RunReportLayout layout;
};

RunCommand run_command(const OptionValues& options);

}  // namespace normgen::tb
