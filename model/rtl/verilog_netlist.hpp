#pragma once
// Verilog of an elaborated pin-level device, read from the SystemC hierarchy itself: every
// module of the hierarchy becomes a Verilog module with the same ports, nets and instance names,
// every leaf block an instance of its module in verilog_blocks.hpp. Nothing of the wiring is
// written here a second time, so every open-point switch that changes the elaborated model
// (carry-in, flip-flop S, D of 41, pin 27 wiring) changes the Verilog the same way.
#include <string>
#include <vector>

#include <normgen/pin/device.hpp>

namespace normgen::rtl {

inline constexpr const char* top_module = "ua18419_device";

struct VerilogFile {
    std::string name;  // "<module>.v", or the file list
    std::string text;
};

// One file per module (leaf blocks first, the top `ua18419_device` last) and `files.f`, their
// names in that order. Call after binding is complete (sc_start). `header` heads every file.
std::vector<VerilogFile> device_verilog(const pin::NormalsDevice& device, const std::string& header);

// The header `normgen verilog` writes: the generator and every configuration value.
std::string verilog_header(const DeviceConfig& config);

}  // namespace normgen::rtl
