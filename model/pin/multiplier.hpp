#pragma once
// Multiplier 2, 6, 10: input 1 = register 13 (cos phi), input 2 = the (W+1)-bit shifted N(t)
// from the x2 wiring. The output port carries the W product bits that reach the adder.
#include <normgen/pin/delay_profile.hpp>
#include <normgen/ref/fixed_point.hpp>
#include <normgen/pin/output_driver.hpp>
#include <normgen/pin/types.hpp>

namespace normgen::pin {

class Multiplier : public sc_core::sc_module {
public:
    BusIn in_1, in_2;
    BusOut out;

    Multiplier(sc_core::sc_module_name name, const ref::ArithConfig& arith, sc_core::sc_time delay);
    const ref::ArithConfig& arith() const { return arith_; }

private:
    void evaluate();
    ref::ArithConfig arith_;
    OutputDriver<bus_t> out_driver_;
};

}  // namespace normgen::pin
