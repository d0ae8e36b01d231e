#pragma once
// Compares every strobed normal, raw code for raw code, with the reference arithmetic of the
// same configuration run in lock-step, and measures it against the ideal slerp.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/error_log.hpp"
#include "sim/line_job.hpp"
#include <normgen/ref/line_record.hpp>

namespace normgen::tb {

struct ScoreboardSummary {
    long long lines = 0;
    long long normals = 0;
    long long mismatches = 0;
    // Wraps of the W-bit blocks, counted per slice; each pixel with one is reported with its blocks.
    long long result_overflows = 0;     // components of a normal that differ from an unbounded datapath
    long long product_overflows = 0;    // multiplier 2/6/10 product cuts that wrapped
    long long adder_overflows = 0;      // adder 1/5/9 sums that wrapped (undo a product wrap when the normal fits)
    std::optional<long long> first_overflow_t;  // the first pixel with any wrap
    std::string first_overflow_blocks;          // its blocks, "multiplier_10,adder_9"
    double max_angle_deg = 0, max_lsb = 0, max_norm_error = 0;
};

class Scoreboard : public LineListener, public StrobeListener {
public:
    // keep_rows: which lines (0, 1, ... in the order they run) keep their per-pixel rows; the
    // others keep a summarised record (LineRecord::summarised). Empty: every line. Only with
    // keep_records. model: the records' model column ("pin", "rtl").
    using RowFilter = std::function<bool(long long line)>;
    Scoreboard(const DeviceConfig& config, bool keep_records, RowFilter keep_rows = {}, std::string model = "pin");

    void begin_line(const LineJob& job) override;
    void end_line(LineEnd how) override;
    void on_strobe(const Strobe& strobe) override;

    const ScoreboardSummary& summary() const { return summary_; }
    const std::vector<ref::LineRecord>& records() const { return records_; }
    // The records moved out, once the run is over (a run at the normal cap keeps one copy, not two).
    std::vector<ref::LineRecord> take_records() { return std::move(records_); }
    const ErrorLog& errors() const { return errors_; }

private:
    void check_overflow(const ref::ReferenceNormal& expected);

    DeviceConfig config_;
    std::string model_;
    bool keep_records_;
    std::optional<LineJob> job_;
    RowFilter keep_rows_;
    std::unique_ptr<ref::ReferenceDatapath> reference_;
    ref::LineRecord current_;  // the running line's record, rows or summary
    std::vector<ref::LineRecord> records_;
    ScoreboardSummary summary_;
    ErrorLog errors_{"scoreboard"};
};

}  // namespace normgen::tb
