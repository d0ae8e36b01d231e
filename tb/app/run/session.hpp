#pragma once
// `normgen run` end to end: its output files checked and opened before the simulation, the run,
// the report on `out`, the CSV of the shown line, the VCD and its GTKWave session, all committed
// together. Returns the exit code (0 every check held, 1 a check failed).
#include <ostream>

#include "app/run/request.hpp"

namespace normgen::tb {

int run_session(const RunRequest& request, std::ostream& out);

}  // namespace normgen::tb
