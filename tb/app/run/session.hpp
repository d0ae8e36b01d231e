#pragma once
// `normgen run` end to end: its output files checked and opened before the simulation, the run,
// the report on `out`, the CSV of the shown line, the VCD and its GTKWave session, all committed
// together. Returns the exit code (0 every check held, 1 a check failed).
#include <optional>
#include <ostream>
#include <string>

#include "app/common/named_file.hpp"
#include "report/gtkw_writer.hpp"
#include "report/run_report.hpp"
#include "app/run/run_request.hpp"

namespace normgen::tb {

struct RunFiles {
    std::optional<NamedFile> csv;  // the shown line's per-pixel CSV
    std::optional<NamedFile> vcd;  // X: X.vcd and the session X.gtkw (pin-level model only)
    report::GtkwView gtkw_view = report::GtkwView::first_line;  // what the session opens on
};

int run_session(RunRequest request, const RunFiles& files, const report::RunReportLayout& layout, std::ostream& out);

}  // namespace normgen::tb
