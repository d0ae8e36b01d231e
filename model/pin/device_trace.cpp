#include "device_trace.hpp"

#include <string>

namespace normgen::pin {

namespace {
void trace_bus(sc_core::sc_trace_file* f, const Bus& bus, const std::string& name, int width) {
    sc_core::sc_trace(f, bus.read(), name, width);  // the reference stays valid: it is the signal's value
}

void trace_register(sc_core::sc_trace_file* f, const TwoInputRegister& r, const std::string& scope, int width,
                    bool fig3) {
    trace_bus(f, r.mux_output(), scope + (fig3 ? ".mux_44.out" : ".mux_47.out"), width);
    sc_core::sc_trace(f, r.write_strobe(), scope + (fig3 ? ".and_45.out" : ".and_48.out"));
    sc_core::sc_trace(f, r.storage().stored(), scope + (fig3 ? ".register_46.stored" : ".register_49.stored"), width);
}
}  // namespace

void trace_pins(sc_core::sc_trace_file* f, const DeviceConfig& config, const DevicePins& pins) {
    const auto& arith = config.arith;
    const int w = arith.width;
    const char* axes[3] = {"x", "y", "z"};
    const int n0_pin[3] = {16, 18, 20}, n1_pin[3] = {17, 19, 21}, out_pin[3] = {24, 25, 26};
    for (int i = 0; i < 3; ++i) {
        trace_bus(f, *pins.n0[i], "device.pin_" + std::to_string(n0_pin[i]) + "_" + axes[i] + "_n0", w);
        trace_bus(f, *pins.n1[i], "device.pin_" + std::to_string(n1_pin[i]) + "_" + axes[i] + "_n1", w);
    }
    trace_bus(f, *pins.cos, "device.pin_22_cos", arith.cos_width);
    trace_bus(f, *pins.count, "device.pin_23_count", config.counter_width);
    for (int i = 0; i < 3; ++i) trace_bus(f, *pins.out[i], "device.pin_" + std::to_string(out_pin[i]) + "_" + axes[i], w);
    sc_core::sc_trace(f, *pins.write_n0, "device.pin_27_write_n0");
    sc_core::sc_trace(f, *pins.write_n1, "device.pin_28_write_n1");
    sc_core::sc_trace(f, *pins.write_cos, "device.pin_29_write_cos");
    sc_core::sc_trace(f, *pins.load_n, "device.pin_30_load_n");
    sc_core::sc_trace(f, *pins.start_n, "device.pin_31_start_n");
    sc_core::sc_trace(f, *pins.clock, "device.pin_32_clock");
    sc_core::sc_trace(f, *pins.reset_n, "device.pin_33_reset_n");
    sc_core::sc_trace(f, *pins.valid, "device.pin_34_valid");
    sc_core::sc_trace(f, *pins.busy, "device.pin_35_busy");
}

void trace_device(sc_core::sc_trace_file* f, const NormalsDevice& device, const DevicePins& pins) {
    trace_pins(f, device.config(), pins);
    const auto& arith = device.config().arith;
    const int w = arith.width;
    const char* axes[3] = {"x", "y", "z"};
    sc_core::sc_trace(f, device.net_36(), "device.net_36");
    sc_core::sc_trace(f, device.net_37(), "device.net_37");

    const ControlUnit& cu = device.control_unit_15();
    sc_core::sc_trace(f, cu.flip_flop_39_reset(), "device.control_unit_15.and_38.out");
    sc_core::sc_trace(f, cu.flip_flop_39_q(), "device.control_unit_15.dff_39.q");
    sc_core::sc_trace(f, cu.inverter_40_output(), "device.control_unit_15.inverter_40.out");
    sc_core::sc_trace(f, device.counter_14().count(), "device.counter_14.count", device.config().counter_width);
    trace_bus(f, device.register_13_output(), "device.register_13.out", arith.cos_width);

    for (int i = 0; i < 3; ++i) {
        const Slice& s = device.slice(i);
        const auto& n = s.numbers;
        const std::string scope = std::string("device.slice_") + axes[i];
        trace_register(f, s.register_prev(), scope + ".register_" + std::to_string(n.register_prev), w, true);
        trace_register(f, s.register_cur(), scope + ".register_" + std::to_string(n.register_cur), w, false);
        trace_bus(f, s.prev_inverted(), scope + ".register_" + std::to_string(n.register_prev) + ".out_n", w);
        trace_bus(f, s.cur(), scope + ".register_" + std::to_string(n.register_cur) + ".out", w);
        trace_bus(f, s.shifted(), scope + ".shift_wiring_" + std::to_string(n.multiplier) + ".out", w + 1);
        trace_bus(f, s.product(), scope + ".multiplier_" + std::to_string(n.multiplier) + ".out", w);
    }
}

}  // namespace normgen::pin
