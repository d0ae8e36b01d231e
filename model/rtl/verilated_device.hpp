#pragma once
// The device as its generated Verilog, Verilated, with the 20 pins of the pin-level device
// (`normgen run --model rtl`, docs/rtl.md). The Verilog is read from a pin-level twin elaborated
// inside this module, never driven, so it is what `normgen verilog` writes for the same
// configuration; it is generated, built or found in the cache, and loaded at the end of
// elaboration, when the twin's binding is complete.
#include <filesystem>
#include <memory>

#include <normgen/rtl/device_harness.hpp>
#include <normgen/pin/pin_bundle.hpp>
#include <normgen/rtl/verilated_library.hpp>

namespace normgen::rtl {

class VerilatedDevice : public sc_core::sc_module, public pin::DevicePorts {
public:
    // `coverage_file` not empty: Verilated with --coverage, and Verilator's coverage.dat of the run
    // written there when the device is destroyed (tools/coverage.py merges it, docs/coverage.md).
    VerilatedDevice(sc_core::sc_module_name name, const DeviceConfig& config, std::string coverage_file = "");
    ~VerilatedDevice() override;

    const DeviceConfig& config() const { return config_; }
    const std::filesystem::path& library() const { return library_; }  // set once elaborated

private:
    void end_of_elaboration() override;
    // Every input pin into the model, one settle, every output pin out (written on change only,
    // so 34/35 move in the delta after the input edge that moves them).
    void evaluate();

    DeviceConfig config_;
    DeviceHarness twin_;
    std::filesystem::path library_;
    std::string coverage_file_;
    std::unique_ptr<VerilatedModel> model_;
};

}  // namespace normgen::rtl
