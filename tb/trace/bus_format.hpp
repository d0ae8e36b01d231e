#pragma once
// What each bus of the VCD holds (model/pin/device_trace.cpp's names, under "device."), as
// docs/number-formats.md gives it: normals in signed fixed point with W - 2 fraction bits, cos phi
// in unsigned fixed point with C - 1, counts as integers. The testbench traces a decimal copy
// beside every fixed-point bus (trace/decimal_copy.hpp) and the GTKWave session shows the copies.
#include <string>

#include <normgen/ref/device_config.hpp>

namespace normgen::trace {

struct BusFormat {
    bool is_signed;
    int fraction;  // 0: an integer
};

// The format of the traced bus `name`: "device.pin_23_count" and "device.counter_14.count" are
// counts, "device.pin_22_cos" and "device.register_13.out" cos phi, every other bus a normal.
inline BusFormat bus_format(const std::string& name, const DeviceConfig& config) {
    if (name == "device.pin_23_count" || name == "device.counter_14.count") return {false, 0};
    if (name == "device.pin_22_cos" || name == "device.register_13.out") return {false, config.arith.cos_width - 1};
    return {true, config.arith.width - 2};
}

// The VCD name of a bus's decimal copy: "device.pin_24_x" -> "device.pin_24_x_decimal".
inline const char* const decimal_copy_suffix = "_decimal";

}  // namespace normgen::trace
