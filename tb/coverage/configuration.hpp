#pragma once
// Covergroup `configuration`: the register widths W and C, rounding x carry-in x variant, each
// open-point switch, counter 14's width and the model in the device slot (docs/coverage.md).
// Sampled once per testbench (pin, rtl) and per TLM bench.
#include "coverage/covergroup.hpp"
#include <normgen/ref/device_config.hpp>

namespace normgen::coverage {

enum class DeviceSlot { pin, rtl, tlm };

Covergroup make_configuration();
void sample_configuration(const DeviceConfig& config, DeviceSlot slot);

}  // namespace normgen::coverage
