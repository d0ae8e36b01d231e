#pragma once
// The x2 "wiring shift" in front of multipliers 2, 6, 10: bit i of the register goes to bit i+1
// of the multiplier's input 2, and bit 0 is grounded. No logic, only wires; a module here so
// that the grounded bit is a visible connection in the netlist and the shifted bus in the VCD.
#include <normgen/pin/types.hpp>

namespace normgen::pin {

class ShiftWiring : public sc_core::sc_module {
public:
    BusIn in;        // W bits from register 4/8/12
    WireIn bit_0;    // the grounded least significant bit
    BusOut out;      // W+1 bits into the multiplier

    explicit ShiftWiring(sc_core::sc_module_name name);

private:
    void connect();
};

}  // namespace normgen::pin
