#pragma once
// A GTKWave save file for the VCD of `normgen run --vcd`: the signals grouped as in Fig. 1 and
// Fig. 2 (pins, control unit 15 with counter 14, register 13, the X / Y / Z slices) under aliases
// with the patent's names, normals and cos phi as the VCD's decimal copies (trace/bus_format.hpp),
// the raw codes of pins 16-26 and register 13 in a group of their own, pins 24-26 also as analog
// traces, every group open, so `gtkwave run.vcd run.gtkw` opens a ready review: on the first line's load
// pulses, Start and first strobes (the marker at Start, marker A at 35's fall), or on the whole run.
#include <cstdint>
#include <string>

#include <normgen/ref/device_config.hpp>
#include "report/vcd_landmarks.hpp"

namespace normgen::report {

// FILE -> FILE.vcd, as the testbench names the VCD (a name already ending in ".vcd" or ".fst" is kept).
std::string vcd_path_for(const std::string& vcd_option);

// FILE.vcd or FILE.fst -> FILE.gtkw (any other name gets ".gtkw" appended).
std::string gtkw_path_for(const std::string& vcd_path);

// What the VCD holds: the pin model's pins, nets and block outputs, or the 20 pins alone (the
// Verilated device of --model rtl has no inner signals in the VCD).
enum class TracedSignals { pins_and_blocks, pins_only };

// What the session opens on (run --gtkw-view): the first line's handshake, or the whole run.
enum class GtkwView { first_line, whole };

// The time window [begin, end) in ps the first-line view shows: from just before the first load
// pulse to a little past the fourth strobe (or 35's fall when it comes soon after); the whole
// run when the VCD gave no Start.
struct TimeWindow {
    std::uint64_t begin_ps = 0, end_ps = 0;
};
TimeWindow opening_window(const FirstLine& first, std::uint64_t end_ps, GtkwView view);

// The save-file text for a VCD of a device with this configuration whose run ended at end_ps;
// it names only signals the VCD has, so GTKWave finds every one. `first`: the landmarks read
// from the VCD (first_line_landmarks) that the first-line view and the markers use.
std::string gtkw_session(const std::string& vcd_path, const DeviceConfig& config, std::uint64_t end_ps,
                         TracedSignals traced = TracedSignals::pins_and_blocks, const FirstLine& first = {},
                         GtkwView view = GtkwView::first_line);

}  // namespace normgen::report
