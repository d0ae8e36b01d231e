#include <normgen/rtl/device_harness.hpp>

namespace normgen::rtl {

DeviceHarness::DeviceHarness(sc_core::sc_module_name name, const DeviceConfig& config)
    : sc_module(name), device_("device", config) {
    pins_.bind(device_);
}

}  // namespace normgen::rtl
