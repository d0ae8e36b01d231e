#pragma once
// `normgen ref` end to end: each line through the reference arithmetic alone (no simulation),
// the first printed in full on `out` (a row per line with several), its CSV.
#include <optional>
#include <ostream>
#include <vector>

#include <normgen/ref/device_config.hpp>
#include <normgen/ref/line_setup.hpp>
#include "app/common/device_options.hpp"
#include "report/run_report.hpp"
#include "app/common/named_file.hpp"

namespace normgen::tb {

struct RefRequest {
    DeviceConfig config;
    std::vector<ref::LineSetup> lines;
    report::RunReportLayout layout;
    std::optional<NamedFile> csv;
};

// What CLI11 fills from ref's options (its command.cpp declares them).
struct RefOptions {
    DeviceOptions device;
    LineOptions line;
    SetupOptions setup;
    ReportOptions report;
    std::optional<std::string> lines, csv;
};

// The request of ref's options: the device, the lines, the layout, the CSV.
RefRequest ref_request(const RefOptions& options);

void ref_session(const RefRequest& request, std::ostream& out);

}  // namespace normgen::tb
