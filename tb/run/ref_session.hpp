#pragma once
// `normgen ref` end to end: each line through the reference arithmetic alone (no simulation),
// the first printed in full on `out` (a row per line with several), its CSV.
#include <optional>
#include <ostream>
#include <vector>

#include "run/option_values.hpp"
#include "report/run_report.hpp"
#include "run/run_session.hpp"

namespace normgen::tb {

struct RefJob {
    DeviceConfig config;
    std::vector<ref::LineSetup> lines;
    report::RunReportLayout layout;
    std::optional<NamedFile> csv;
};

// The job of ref's options (tb/cli declares them): the device, the lines, the layout, the CSV.
RefJob ref_job(const OptionValues& options);

void ref_session(const RefJob& job, std::ostream& out);

}  // namespace normgen::tb
