#pragma once
// `normgen run`'s options (tb/cli declares them) as a run: the model, the device, the lines with
// at most one misuse, the clock and delays; the output files; the report's layout.
#include "run/option_values.hpp"
#include "report/run_report.hpp"
#include "run/run_request.hpp"
#include "run/run_session.hpp"

namespace normgen::tb {

struct RunCommand {
    RunRequest request;
    RunFiles files;
    report::RunReportLayout layout;
};

RunCommand run_command(const OptionValues& options);

}  // namespace normgen::tb
