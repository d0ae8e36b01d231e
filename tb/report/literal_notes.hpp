#pragma once
// Before a run, says what each literal (patent-as-written) switch in the configuration is known
// to do, so a failing literal run reads as a finding rather than a model bug.
#include <ostream>

#include <normgen/ref/device_config.hpp>

namespace normgen::report {

void print_literal_notes(std::ostream& out, const DeviceConfig& config);

}  // namespace normgen::report
