#pragma once
// Adder 1, 5, 9: A (inverted N(t-1) from register 3/7/11) + B (product) + carry-in, W bits.
#include <normgen/pin/delay_profile.hpp>
#include <normgen/pin/output_driver.hpp>
#include <normgen/pin/types.hpp>

namespace normgen::pin {

class Adder : public sc_core::sc_module {
public:
    BusIn in_a, in_b;
    WireIn carry_in;
    BusOut out;

    Adder(sc_core::sc_module_name name, int width, sc_core::sc_time delay);
    int width() const { return width_; }

private:
    void evaluate();
    int width_;
    OutputDriver<bus_t> out_driver_;
};

}  // namespace normgen::pin
