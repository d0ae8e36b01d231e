#pragma once
// The one name of the SystemC model a line runs through, for every command and bench: the
// pin-level model (model/pin), the TLM model (model/tlm), or the generated Verilog, Verilated, in
// the pin-level testbench's device slot (model/rtl, docs/rtl.md). The testbench's slot holds pin
// or rtl; app/common/model.hpp says which models have pins and take delays.
namespace normgen::tb {

enum class Model { pin, tlm, rtl };

}  // namespace normgen::tb
