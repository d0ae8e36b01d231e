#pragma once
// Verilog-2005 source of every leaf block of the pin model (model/pin), one module each, with
// the SystemC ports' names. Their behaviour is the SystemC block's, written once more in
// Verilog; how they are wired is not written here but read from the elaborated model
// (verilog_netlist.hpp).
#include <string>

namespace normgen::rtl {

// The module `name` (as LeafBlock::module names it); std::out_of_range if there is none.
const std::string& leaf_module_source(const std::string& name);

}  // namespace normgen::rtl
