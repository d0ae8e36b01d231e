#pragma once
// A GTKWave save file for the VCD of `normgen run --vcd`: the signals grouped as in Fig. 1 and
// Fig. 2 (pins, control unit 15 with counter 14, register 13, the X / Y / Z slices) under aliases
// with the patent's names, normals and cos phi in fixed point, pins 24-26 also as analog traces,
// zoomed to the whole run, so `gtkwave run.vcd run.gtkw` opens a ready review.
#include <cstdint>
#include <string>

#include <normgen/ref/device_config.hpp>

namespace normgen::report {

// FILE -> FILE.vcd, as the testbench names the VCD (a name already ending in ".vcd" or ".fst" is kept).
std::string vcd_path_for(const std::string& vcd_option);

// FILE.vcd or FILE.fst -> FILE.gtkw (any other name gets ".gtkw" appended).
std::string gtkw_path_for(const std::string& vcd_path);

// What the VCD holds: the pin model's pins, nets and block outputs, or the 20 pins alone (the
// Verilated device of --model rtl has no inner signals in the VCD).
enum class TracedSignals { pins_and_blocks, pins_only };

// The save-file text for a VCD of a device with this configuration whose run ended at end_ps;
// it names only signals the VCD has, so GTKWave finds every one.
std::string gtkw_session(const std::string& vcd_path, const DeviceConfig& config, std::uint64_t end_ps,
                         TracedSignals traced = TracedSignals::pins_and_blocks);

}  // namespace normgen::report
