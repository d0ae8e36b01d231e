#include <normgen/pin/device.hpp>

namespace normgen::pin {

NormalsDevice::NormalsDevice(sc_core::sc_module_name name, const DeviceConfig& config, const DelayProfile& delays)
    : sc_module(name),
      config_(config),
      register_13_("register_13", config.arith.cos_width, Coding::unsigned_binary, RegisterOutput::direct, delays.reg),
      counter_14_("counter_14", config.counter_width, delays.counter),
      control_unit_15_("control_unit_15", config.variant, delays),
      net_36_("net_36", true),
      net_37_("net_37", true),
      net_register_13_out_("net_register_13_out") {
    config_.validate();
    const SliceNumbers* numbers[3] = {&slice_x_numbers, &slice_y_numbers, &slice_z_numbers};
    const char* names[3] = {"slice_x", "slice_y", "slice_z"};
    for (int i = 0; i < 3; ++i) slices_[i] = std::make_unique<Slice>(names[i], *numbers[i], config_, delays);

    BusIn* n0_pins[3] = {&pin_16_x_n0, &pin_18_y_n0, &pin_20_z_n0};
    BusIn* n1_pins[3] = {&pin_17_x_n1, &pin_19_y_n1, &pin_21_z_n1};
    BusOut* out_pins[3] = {&pin_24_x, &pin_25_y, &pin_26_z};
    for (int i = 0; i < 3; ++i) {
        Slice& s = *slices_[i];
        s.pin_n0(*n0_pins[i]);
        s.pin_n1(*n1_pins[i]);
        s.cos_phi(net_register_13_out_);
        s.net_36(net_36_);
        s.pin_35(pin_35_busy);
        s.pin_out(*out_pins[i]);
    }
    wire_pin_27_and_28();

    register_13_.data(pin_22_cos);
    register_13_.write(pin_29_write_cos);
    register_13_.out(net_register_13_out_);

    counter_14_.data(pin_23_count);
    counter_14_.load_n(pin_30_load_n);
    counter_14_.count_down(net_36_);
    counter_14_.borrow_n(net_37_);

    control_unit_15_.in_1(net_37_);
    control_unit_15_.in_2(pin_31_start_n);
    control_unit_15_.in_3(pin_32_clock);
    control_unit_15_.in_4(pin_33_reset_n);
    control_unit_15_.out_1(net_36_);
    control_unit_15_.out_2(pin_35_busy);
    control_unit_15_.out_3(pin_34_valid);
}

void NormalsDevice::wire_pin_27_and_28() {
    Slice &x = *slices_[0], &y = *slices_[1], &z = *slices_[2];
    if (config_.variant.pin27_wiring == Pin27Wiring::description) {
        for (Slice* s : {&x, &y, &z}) {
            s->write_prev(pin_27_write_n0);
            s->write_cur(pin_28_write_n1);
        }
        return;
    }
    // Claim 1: pin 27 -> first, second and fifth registers (3, 4, 11); pin 28 -> second, fourth
    // and sixth (4, 8, 12); nothing drives the third (7).
    short_27_28_ = std::make_unique<AndGate>("short_27_28", sc_core::SC_ZERO_TIME);
    net_short_27_28_ = std::make_unique<Wire>("net_short_27_28");
    floating_input_ = std::make_unique<Wire>("net_floating_input", true);
    short_27_28_->in_1(pin_27_write_n0);
    short_27_28_->in_2(pin_28_write_n1);
    short_27_28_->out(*net_short_27_28_);
    x.write_prev(pin_27_write_n0);
    x.write_cur(*net_short_27_28_);
    y.write_prev(*floating_input_);
    y.write_cur(pin_28_write_n1);
    z.write_prev(pin_27_write_n0);
    z.write_cur(pin_28_write_n1);
}

}  // namespace normgen::pin
