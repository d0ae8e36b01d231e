#pragma once
// Control unit 15 (Fig. 2): AND 38, D flip-flop 39, inverter 40, D flip-flop 41, AND 42,
// inverter 43. Input 1 = net 37 (borrow), 2 = pin 31 (Start), 3 = pin 32 (clock),
// 4 = pin 33 (reset); output 1 = net 36, 2 = pin 35 (End/busy), 3 = pin 34 (data valid).
#include <normgen/pin/and_gate.hpp>
#include <normgen/pin/d_flip_flop.hpp>
#include <normgen/pin/inverter.hpp>
#include <normgen/ref/variant.hpp>

namespace normgen::pin {

class ControlUnit : public sc_core::sc_module {
public:
    WireIn in_1, in_2, in_3, in_4;
    WireOut out_1, out_2, out_3;

    ControlUnit(sc_core::sc_module_name name, const Variant& variant, const DelayProfile& delays);

    const Wire& flip_flop_39_q() const { return q_39_; }
    const Wire& flip_flop_39_reset() const { return and_38_out_; }
    const Wire& inverter_40_output() const { return inverter_40_out_; }

private:
    AndGate and_38_;
    DFlipFlop dff_39_;
    Inverter inverter_40_;
    DFlipFlop dff_41_;
    AndGate and_42_;
    Inverter inverter_43_;
    Wire ground_, logic_1_;
    Wire and_38_out_, q_39_, q_n_39_, inverter_40_out_, q_n_41_;
};

}  // namespace normgen::pin
