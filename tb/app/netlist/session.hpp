#pragma once
// `normgen netlist` end to end: the device of `config` elaborated in the testbench, one
// "port signal" line on `out` for every port of every leaf module.
#include <ostream>

#include <normgen/ref/device_config.hpp>

namespace normgen::tb {

void netlist_session(const DeviceConfig& config, std::ostream& out);

}  // namespace normgen::tb
