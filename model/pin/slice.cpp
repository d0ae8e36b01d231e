#include <normgen/pin/slice.hpp>

namespace normgen::pin {

const SliceNumbers slice_x_numbers{'x', 1, 2, 3, 4, 16, 17, 24};
const SliceNumbers slice_y_numbers{'y', 5, 6, 7, 8, 18, 19, 25};
const SliceNumbers slice_z_numbers{'z', 9, 10, 11, 12, 20, 21, 26};

namespace {
std::string numbered(const char* prefix, int number, const char* suffix = "") {
    return std::string(prefix) + std::to_string(number) + suffix;
}
}  // namespace

Slice::Slice(sc_core::sc_module_name name, const SliceNumbers& n, const DeviceConfig& config,
             const DelayProfile& delays)
    : sc_module(name),
      pin_n0(numbered("pin_", n.pin_n0).c_str()),
      pin_n1(numbered("pin_", n.pin_n1).c_str()),
      cos_phi("cos_phi"),
      write_prev("write_prev"),
      write_cur("write_cur"),
      net_36("net_36"),
      pin_35("pin_35"),
      pin_out(numbered("pin_", n.pin_out).c_str()),
      numbers(n),
      adder_(numbered("adder_", n.adder).c_str(), config.arith.width, delays.adder),
      multiplier_(numbered("multiplier_", n.multiplier).c_str(), config.arith, delays.multiplier),
      shift_(numbered("shift_wiring_", n.multiplier).c_str()),
      register_prev_(numbered("register_", n.register_prev).c_str(), RegisterFigure::fig3_inverted, config.arith.width,
                     config.variant.mux_select, delays),
      register_cur_(numbered("register_", n.register_cur).c_str(), RegisterFigure::fig4_direct, config.arith.width,
                    config.variant.mux_select, delays),
      ground_("ground", false),
      logic_1_("logic_1", true),
      prev_out_n_(numbered("net_register_", n.register_prev, "_out_n").c_str()),
      cur_out_(numbered("net_register_", n.register_cur, "_out").c_str()),
      shifted_(numbered("net_shift_wiring_", n.multiplier, "_out").c_str()),
      product_(numbered("net_multiplier_", n.multiplier, "_out").c_str()) {
    register_prev_.data_1(pin_n0);
    register_prev_.data_2(cur_out_);
    register_prev_.control_1(write_prev);
    register_prev_.control_2(net_36);
    register_prev_.control_3(pin_35);
    register_prev_.out(prev_out_n_);

    register_cur_.data_1(pin_n1);
    register_cur_.data_2(pin_out);
    register_cur_.control_1(write_cur);
    register_cur_.control_2(net_36);
    register_cur_.control_3(pin_35);
    register_cur_.out(cur_out_);

    shift_.in(cur_out_);
    shift_.bit_0(ground_);
    shift_.out(shifted_);

    multiplier_.in_1(cos_phi);
    multiplier_.in_2(shifted_);
    multiplier_.out(product_);

    adder_.in_a(prev_out_n_);
    adder_.in_b(product_);
    // Open point 1: the patent grounds the carry-in; exact subtraction needs it at 1.
    adder_.carry_in(config.arith.carry_in ? logic_1_ : ground_);
    adder_.out(pin_out);
}

}  // namespace normgen::pin
