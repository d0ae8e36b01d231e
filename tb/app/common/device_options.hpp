#pragma once
// The options several commands share, declared once (app/common/option.hpp) with the typed slots
// CLI11 fills: the device configuration (widths, rounding, variant and its per-open-point switches),
// the line (N_A, N_B, pixel count), the set-up (run, ref, sweep) and the report (run, ref).
// app/common/device_request reads them.
#include <optional>
#include <string>

#include "app/common/command_line.hpp"
#include "app/common/threads.hpp"

namespace normgen::tb {

struct DeviceOptions {
    std::optional<std::string> variant, rounding, ff_set, ff41_d, mux_select, start_edge, pin27_wiring, counter_load;
    std::optional<long long> width, cos_width, carry_in, counter_width;
};

struct LineOptions {
    std::optional<std::string> na, nb;
    std::optional<long long> pixels;
};

struct SetupOptions {
    std::optional<std::string> setup;  // exact|device
    std::optional<long long> setup_guard_bits;
};

struct ReportOptions {
    std::optional<long long> rows;
    std::optional<double> target_shade8;
    bool quiet = false;
};

// `run` and `ref` keep every normal of a run in memory, so a run has at most this many (its cost
// at the limit: docs/performance.md, "The command line's limits").
constexpr long long max_recorded_normals = 1LL << 22;

// Clock 32's period and the TLM initiator's quantum in ns, as run and compare take them
// (app/common/clock_request).
constexpr double max_clock_ns = 1e9, default_clock_ns = 100, max_quantum_ns = 1e9;

}  // namespace normgen::tb

namespace normgen::cli {

// The declarations, for the requests that read them and the commands that show them beside theirs
// (sweep's --widths defaults to --width's).
extern const TextOption variant_option, rounding_option, ff_set_option, ff41_d_option, mux_select_option,
    start_edge_option, pin27_wiring_option, counter_load_option;
extern const IntegerOption width_option, cos_width_option, carry_in_option, counter_width_option;
extern const TextOption na_option, nb_option;
extern const IntegerOption pixels_option;
extern const TextOption lines_file_option;  // --lines FILE (run, ref)
extern const TextOption setup_option;
extern const IntegerOption setup_guard_bits_option;
extern const IntegerOption rows_option;
extern const NumberOption target_shade8_option;
extern const FlagOption quiet_option;
// The command that chooses widths for a line of N pixels, as the verdict of run and ref suggests it.
inline const char* const widths_command = "normgen widths --pixels";
extern const TextOption coverage_option;  // run, compare
extern const IntegerOption threads_option;  // sweep, widths: 1..max_threads, default every core (all_cores)

void add_device_options(Command& c, tb::DeviceOptions& o);  // --variant, --width, ...
void add_line_options(Command& c, tb::LineOptions& o);      // --na, --nb, --pixels
void add_setup_options(Command& c, tb::SetupOptions& o);    // --setup, --setup-guard-bits
void add_report_options(Command& c, tb::ReportOptions& o);  // --rows, --target-shade8, --quiet

}  // namespace normgen::cli
