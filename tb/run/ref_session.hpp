#pragma once
// `normgen ref` end to end: each line through the reference arithmetic alone (no simulation),
// the first printed in full on `out` (a row per line with several), its CSV.
#include <optional>
#include <ostream>
#include <vector>

#include "run_report.hpp"
#include "run_session.hpp"

namespace normgen::tb {

void ref_session(const DeviceConfig& config, const std::vector<ref::LineSetup>& lines,
                 const report::RunReportLayout& layout, const std::optional<NamedFile>& csv, std::ostream& out);

}  // namespace normgen::tb
