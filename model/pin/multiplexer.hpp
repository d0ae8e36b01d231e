#pragma once
// Two-input bus multiplexer (44, 47), select = control 3 = pin 35. Which input a 0 selects is
// open point 5: the text says input 2 (the feedback); a working device needs input 1 (the pins).
#include <normgen/pin/delay_profile.hpp>
#include <normgen/pin/output_driver.hpp>
#include <normgen/pin/types.hpp>
#include <normgen/ref/variant.hpp>

namespace normgen::pin {

class Multiplexer : public sc_core::sc_module {
public:
    BusIn in_1, in_2;
    WireIn select;
    BusOut out;

    Multiplexer(sc_core::sc_module_name name, MuxSelect polarity, sc_core::sc_time delay);
    bool zero_selects_in_1() const { return zero_selects_in_1_; }

private:
    void evaluate();
    bool zero_selects_in_1_;
    OutputDriver<bus_t> out_driver_;
};

}  // namespace normgen::pin
