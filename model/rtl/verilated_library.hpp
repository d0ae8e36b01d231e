#pragma once
// The generated Verilog of one configuration as a loaded shared object: Verilated (`verilator
// --cc -O3`), compiled with a small generated C-ABI glue (create / eval / destroy, the pins as
// 64-bit values), cached by a hash of everything it is built from (docs/rtl.md).
#include <cstdint>
#include <filesystem>
#include <iterator>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <normgen/ref/device_config.hpp>
#include <normgen/pin/pin_list.hpp>
#include <normgen/rtl/verilog_netlist.hpp>

namespace normgen::rtl {

// The glue's pin order: pin_list.hpp's, inputs (16-23, 27-33) then outputs (24-26, 34, 35).
inline constexpr int glue_outputs = pin::device_driven_pins();
inline constexpr int glue_inputs = static_cast<int>(std::size(pin::pin_table)) - glue_outputs;

// The Verilated device could not be built or loaded (verilator or the compiler missing or failing, the
// cache unusable): not bad input but the machine; the command line prefixes the model it was asked for.
class LibraryError : public std::runtime_error {
public:
    explicit LibraryError(const std::string& what) : std::runtime_error(what) {}
};

// NORMGEN_RTL_CACHE if set, else $XDG_CACHE_HOME/normgen/rtl, else ~/.cache/normgen/rtl.
std::filesystem::path rtl_cache_directory();

// The shared object of `files` (device_verilog's output for `config`): found in the cache, or
// built into a temporary directory beside the entries and renamed into place, so processes
// building the same entry at once leave one complete entry. Throws LibraryError, one line,
// when verilator or the compiler is missing or fails (the build log's path in the message).
// `coverage`: Verilated with --coverage (line, toggle, branch points; its own cache entry), the
// library then exports normgen_rtl_write_coverage.
std::filesystem::path verilated_library(const std::vector<VerilogFile>& files, const DeviceConfig& config,
                                        bool coverage = false);

// One instance of the Verilated device in a loaded library.
class VerilatedModel {
public:
    explicit VerilatedModel(const std::filesystem::path& library);
    ~VerilatedModel();
    VerilatedModel(const VerilatedModel&) = delete;
    VerilatedModel& operator=(const VerilatedModel&) = delete;

    // Sets the inputs (masked to their widths), settles the design, reads the outputs (buses
    // sign-extended as on the pin-level model's nets).
    void eval(const std::uint64_t (&in)[glue_inputs], std::int64_t (&out)[glue_outputs]) { eval_(instance_, in, out); }
    // Verilator's coverage counts so far, as its coverage.dat, to `path`; false for a library
    // built without coverage.
    bool write_coverage(const std::string& path) const;

private:
    void* library_ = nullptr;
    void* instance_ = nullptr;
    void (*eval_)(void*, const std::uint64_t*, std::int64_t*) = nullptr;
    void (*destroy_)(void*) = nullptr;
    void (*write_coverage_)(void*, const char*) = nullptr;
};

}  // namespace normgen::rtl
