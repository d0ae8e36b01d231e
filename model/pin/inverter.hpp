#pragma once
// Inverter (40, 43).
#include <normgen/pin/delay_profile.hpp>
#include <normgen/pin/output_driver.hpp>
#include <normgen/pin/types.hpp>

namespace normgen::pin {

class Inverter : public sc_core::sc_module {
public:
    WireIn in;
    WireOut out;

    Inverter(sc_core::sc_module_name name, sc_core::sc_time delay);

private:
    void evaluate();
    OutputDriver<bool> out_driver_;
};

}  // namespace normgen::pin
