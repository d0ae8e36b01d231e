#pragma once
// The registers with two data inputs. Fig. 3 (registers 3, 7, 11): multiplexer 44, AND 45,
// register 46 with inverted output. Fig. 4 (registers 4, 8, 12): multiplexer 47, AND 48,
// register 49 with direct output. Control 1 (pin 27/28) AND control 2 (net 36) is the write
// strobe; control 3 (pin 35) selects the multiplexer input.
#include <normgen/pin/and_gate.hpp>
#include <normgen/pin/data_register.hpp>
#include <normgen/pin/multiplexer.hpp>

namespace normgen::pin {

enum class RegisterFigure { fig3_inverted, fig4_direct };

class TwoInputRegister : public sc_core::sc_module {
public:
    BusIn data_1, data_2;
    WireIn control_1, control_2, control_3;
    BusOut out;  // "out_n" for Fig. 3

    TwoInputRegister(sc_core::sc_module_name name, RegisterFigure figure, int width, MuxSelect polarity,
                     const DelayProfile& delays);

    const DataRegister& storage() const { return storage_; }
    const Bus& mux_output() const { return mux_out_; }
    const Wire& write_strobe() const { return write_; }

private:
    Multiplexer mux_;
    AndGate gate_;
    DataRegister storage_;
    Bus mux_out_;
    Wire write_;
};

}  // namespace normgen::pin
