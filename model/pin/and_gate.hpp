#pragma once
// Two-input AND gate (elements "I" 38, 42, 45, 48).
#include <normgen/pin/delay_profile.hpp>
#include <normgen/pin/output_driver.hpp>
#include <normgen/pin/types.hpp>

namespace normgen::pin {

class AndGate : public sc_core::sc_module {
public:
    WireIn in_1, in_2;
    WireOut out;

    AndGate(sc_core::sc_module_name name, sc_core::sc_time delay);

private:
    void evaluate();
    OutputDriver<bool> out_driver_;
};

}  // namespace normgen::pin
