#include "verilated_device.hpp"

namespace normgen::rtl {

VerilatedDevice::VerilatedDevice(sc_core::sc_module_name name, const DeviceConfig& config)
    : sc_module(name), config_(config), twin_("twin", config) {
    SC_METHOD(evaluate);
    sensitive << pin_16_x_n0 << pin_17_x_n1 << pin_18_y_n0 << pin_19_y_n1 << pin_20_z_n0 << pin_21_z_n1
              << pin_22_cos << pin_23_count << pin_27_write_n0 << pin_28_write_n1 << pin_29_write_cos
              << pin_30_load_n << pin_31_start_n << pin_32_clock << pin_33_reset_n;
}

void VerilatedDevice::end_of_elaboration() {
    library_ = verilated_library(device_verilog(twin_.device(), verilog_header(config_)), config_);
    model_ = std::make_unique<VerilatedModel>(library_);
}

void VerilatedDevice::evaluate() {
    const std::uint64_t in[glue_inputs] = {
        static_cast<std::uint64_t>(pin_16_x_n0.read()), static_cast<std::uint64_t>(pin_17_x_n1.read()),
        static_cast<std::uint64_t>(pin_18_y_n0.read()), static_cast<std::uint64_t>(pin_19_y_n1.read()),
        static_cast<std::uint64_t>(pin_20_z_n0.read()), static_cast<std::uint64_t>(pin_21_z_n1.read()),
        static_cast<std::uint64_t>(pin_22_cos.read()),  static_cast<std::uint64_t>(pin_23_count.read()),
        pin_27_write_n0.read(), pin_28_write_n1.read(), pin_29_write_cos.read(), pin_30_load_n.read(),
        pin_31_start_n.read(),  pin_32_clock.read(),    pin_33_reset_n.read()};
    std::int64_t out[glue_outputs];
    model_->eval(in, out);
    pin_24_x.write(out[0]);
    pin_25_y.write(out[1]);
    pin_26_z.write(out[2]);
    pin_34_valid.write(out[3] != 0);
    pin_35_busy.write(out[4] != 0);
}

}  // namespace normgen::rtl
