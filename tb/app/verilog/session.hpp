#pragma once
// `normgen verilog` end to end: the elaborated pin-level model of `config` written as Verilog-2005
// into `dir` (created if missing; model/rtl, docs/rtl.md), the summary on `out`.
#include <ostream>
#include <string>

#include <normgen/ref/device_config.hpp>

namespace normgen::tb {

void verilog_session(const DeviceConfig& config, const std::string& dir, std::ostream& out);

}  // namespace normgen::tb
