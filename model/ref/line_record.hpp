#pragma once
// What one run of one line produced, whichever model produced it: the loaded N(0), N(1) and
// every strobed normal, with errors against the ideal slerp. Feeds the report and the CSV.
#include <array>
#include <string>
#include <vector>

#include <normgen/ref/device_config.hpp>
#include <normgen/ref/reference_line.hpp>

namespace normgen::ref {

struct PixelRow {
    long long t = 0;
    std::array<code_t, 3> code{};        // signed register codes
    Vec3 ideal;
    NormalError error;
    double shade8 = 0;                   // 255 |decoded - ideal|: the worst 8-bit shade step it can cause
    std::array<OverflowFlags, 3> overflow{};  // per slice X, Y, Z: which blocks wrapped
    bool result_overflow = false;        // any slice's normal wrapped
    bool in_line = true;                 // false for strobes past pixel n-1 (literal counter)
};

// The summary of LineRecord, accumulated one strobe at a time in the order of the rows: the same
// values the rows give (a summarised record keeps it instead of its rows).
struct LineStats {
    double max_angle_deg = 0, sum_angle2 = 0, max_lsb = 0, max_norm_error = 0, max_shade8 = 0;
    long long max_shade8_t = -1;  // the first pixel at max_shade8
    long long in_line = 0;     // strobes t >= 2 inside the line
    long long overflows = 0;   // strobes whose normal wrapped (result_overflow), in the line or past it
    void add(const PixelRow& row);
};

struct LineRecord {
    std::string model;                   // "ref", "pin", "tlm", "rtl"
    DeviceConfig config;
    LineSetup setup;
    std::vector<PixelRow> rows;          // t = 0, 1 (loaded), then one per strobe
    // Summarised: rows dropped (a line that is neither printed nor written), the summary kept.
    bool summarised = false;
    LineStats stats;                     // valid when summarised

    // Summary over the in-line strobed normals (t >= 2).
    double max_angle_deg() const;
    double max_shade8() const;
    long long max_shade8_t() const;  // the first in-line pixel at max_shade8(); -1 with none
    double rms_angle_deg() const;
    double max_lsb() const;
    double max_norm_error() const;
    long long overflow_count() const;
};

// The blocks that wrapped, in slice order X, Y, Z and data-flow order multiplier then adder:
// "multiplier_2;adder_1;adder_9"; empty when none did. A multiplier wrap the adder's wrap undoes
// leaves the normal right (result_overflow false); the blocks are named all the same.
std::string overflow_blocks(const std::array<OverflowFlags, 3>& flags, char separator = ';');

// One strobe's row as make_record makes it (the error against the ideal slerp, the flags).
PixelRow make_row(const DeviceConfig& config, const LineSetup& setup, const ReferenceNormal& strobe);

// Rows t = 0 and 1 from the set-up, then `strobes` as given.
LineRecord make_record(const std::string& model, const DeviceConfig& config, const LineSetup& setup,
                       const std::vector<ReferenceNormal>& strobes);

}  // namespace normgen::ref
