#include "report/bus_format.hpp"

namespace normgen::report {

BusFormat bus_format(const std::string& name, const DeviceConfig& config) {
    if (name == "device.pin_23_count" || name == "device.counter_14.count") return {false, 0};
    if (name == "device.pin_22_cos" || name == "device.register_13.out") return {false, config.arith.cos_width - 1};
    return {true, config.arith.width - 2};
}

}  // namespace normgen::report
