#include <normgen/pin/device_trace.hpp>

#include <string>

namespace normgen::pin {

namespace {
void trace_bus(sc_core::sc_trace_file* f, const Bus& bus, const std::string& name, int width) {
    sc_core::sc_trace(f, bus.read(), name, width);  // the reference stays valid: it is the signal's value
}

void trace_pin(sc_core::sc_trace_file* f, const Bus& bus, const std::string& name, int width) {
    trace_bus(f, bus, name, width);
}
void trace_pin(sc_core::sc_trace_file* f, const Wire& wire, const std::string& name, int) {
    sc_core::sc_trace(f, wire, name);
}

void trace_register(sc_core::sc_trace_file* f, const TwoInputRegister& r, const std::string& scope, int width,
                    bool fig3) {
    trace_bus(f, r.mux_output(), scope + (fig3 ? ".mux_44.out" : ".mux_47.out"), width);
    sc_core::sc_trace(f, r.write_strobe(), scope + (fig3 ? ".and_45.out" : ".and_48.out"));
    sc_core::sc_trace(f, r.storage().stored(), scope + (fig3 ? ".register_46.stored" : ".register_49.stored"), width);
}
}  // namespace

void trace_pins(sc_core::sc_trace_file* f, const DeviceConfig& config, const PinBundle& pins) {
    const auto bits = [&config](Carries carries) {  // of a bus (a wire is traced as one bit)
        return carries == Carries::cos     ? config.arith.cos_width
               : carries == Carries::count ? config.counter_width
                                           : config.arith.width;
    };
#define NORMGEN_TRACE_PIN(name, carries, driven_by, idle) \
    trace_pin(f, pins.name, "device." #name, bits(Carries::carries));
    NORMGEN_PINS(NORMGEN_TRACE_PIN)
#undef NORMGEN_TRACE_PIN
}

void trace_device(sc_core::sc_trace_file* f, const NormalsDevice& device, const PinBundle& pins) {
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
