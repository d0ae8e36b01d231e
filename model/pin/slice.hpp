#pragma once
// One coordinate slice of Fig. 1 (X: adder 1, multiplier 2, registers 3 and 4; Y: 5, 6, 7, 8;
// Z: 9, 10, 11, 12), instantiated three times by the device.
#include <string>

#include <normgen/pin/adder.hpp>
#include <normgen/ref/device_config.hpp>
#include <normgen/pin/multiplier.hpp>
#include <normgen/pin/shift_wiring.hpp>
#include <normgen/pin/two_input_register.hpp>

namespace normgen::pin {

struct SliceNumbers {
    char axis;                                      // 'x', 'y', 'z'
    int adder, multiplier, register_prev, register_cur;
    int pin_n0, pin_n1, pin_out;
};
extern const SliceNumbers slice_x_numbers, slice_y_numbers, slice_z_numbers;

class Slice : public sc_core::sc_module {
public:
    BusIn pin_n0;          // 16 / 18 / 20: N(0) into register 3 / 7 / 11
    BusIn pin_n1;          // 17 / 19 / 21: N(1) into register 4 / 8 / 12
    BusIn cos_phi;         // output of register 13
    WireIn write_prev;     // control 1 of register 3 / 7 / 11
    WireIn write_cur;      // control 1 of register 4 / 8 / 12
    WireIn net_36;         // control 2 of both registers
    WireIn pin_35;         // control 3 of both registers
    BusOut pin_out;        // 24 / 25 / 26: adder output

    Slice(sc_core::sc_module_name name, const SliceNumbers& numbers, const DeviceConfig& config,
          const DelayProfile& delays);

    const SliceNumbers numbers;
    const TwoInputRegister& register_prev() const { return register_prev_; }
    const TwoInputRegister& register_cur() const { return register_cur_; }
    const Bus& shifted() const { return shifted_; }
    const Bus& product() const { return product_; }
    const Bus& prev_inverted() const { return prev_out_n_; }
    const Bus& cur() const { return cur_out_; }

private:
    Adder adder_;
    Multiplier multiplier_;
    ShiftWiring shift_;
    TwoInputRegister register_prev_, register_cur_;
    Wire ground_, logic_1_;
    Bus prev_out_n_, cur_out_, shifted_, product_;
};

}  // namespace normgen::pin
