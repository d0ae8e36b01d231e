#pragma once
// What the Verilog instance of one elaborated leaf block of the pin model needs: its module
// (verilog_blocks.hpp), the parameter values the SystemC block was built with, and the width of
// each bus port.
#include <systemc>

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace normgen::rtl {

struct LeafBlock {
    std::string module;
    std::vector<std::pair<std::string, long long>> parameters;  // in the module's order
    std::map<std::string, int> bus_widths;                      // by port name; wires are 1 bit
};

// nullopt when `block` is not one of the pin model's leaf classes.
std::optional<LeafBlock> describe_leaf(const sc_core::sc_module& block);

}  // namespace normgen::rtl
