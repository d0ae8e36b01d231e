#pragma once
// VCD tracing of every pin, net and block output under the patent's names. Dotted names become
// VCD scopes: device.slice_x.register_3.register_46.out_n, device.control_unit_15.net_dff_39_q, ...
#include <normgen/pin/device.hpp>

namespace normgen::pin {

// The 20 pins, device.pin_16_x_n0 ... device.pin_35_busy, from the signals the device is bound to
// (the testbench's PinBundle): all a VCD shows of a device without inner nets (--model rtl).
void trace_pins(sc_core::sc_trace_file* file, const DeviceConfig& config, const PinBundle& pins);

// The pins, then nets 36/37 and every block output.
void trace_device(sc_core::sc_trace_file* file, const NormalsDevice& device, const PinBundle& pins);

}  // namespace normgen::pin
