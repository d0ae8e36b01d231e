#include "sim/scoreboard.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "coverage/line.hpp"

namespace normgen::tb {

namespace {
std::string codes(const std::array<ref::code_t, 3>& c, int width) {
    std::ostringstream s;
    s << "0x" << std::hex << ref::to_raw(c[0], width) << ",0x" << ref::to_raw(c[1], width) << ",0x"
      << ref::to_raw(c[2], width);
    return s.str();
}
}  // namespace

Scoreboard::Scoreboard(const DeviceConfig& config, bool keep_records, RowFilter keep_rows, std::string model)
    : config_(config), model_(std::move(model)), keep_records_(keep_records), keep_rows_(std::move(keep_rows)) {}

void Scoreboard::begin_line(const LineJob& job) {
    job_ = job;
    coverage::sample_line(job.setup, config_.max_pixels());
    reference_ = std::make_unique<ref::ReferenceDatapath>(job.setup, config_.arith, /*track_wraps=*/true);
    if (!keep_records_) return;
    // Rows t = 0 and 1 as make_record makes them; the strobes' rows (or their summary) follow.
    current_ = ref::make_record(model_, config_, job.setup, {});
    current_.summarised = keep_rows_ && !keep_rows_(static_cast<long long>(records_.size()));
    if (current_.summarised) current_.rows = {};
}

// The model keeps the hardware's wrap (the pin model and the reference wrap alike, so no
// mismatch); the wrap itself is reported here, with the pixel and every block that wrapped.
void Scoreboard::check_overflow(const ref::ReferenceNormal& expected) {
    const std::string blocks = ref::overflow_blocks(expected.overflow, ',');
    if (blocks.empty()) return;
    std::string wrong;
    for (int i = 0; i < 3; ++i) {
        const auto& f = expected.overflow[i];
        summary_.product_overflows += f.product;
        summary_.adder_overflows += f.adder;
        summary_.result_overflows += f.result;
        if (f.result) wrong += std::string(wrong.empty() ? "" : ",") + "xyz"[i];
    }
    if (!summary_.first_overflow_t) {
        summary_.first_overflow_t = expected.t;
        summary_.first_overflow_blocks = blocks;
    }
    const std::string where = "pixel t=" + std::to_string(expected.t) + ": " + blocks +
                              " wrapped at W=" + std::to_string(config_.arith.width) + ": ";
    if (wrong.empty()) errors_.warning("wrap", where + "the adder's wrap undoes the product's, N(t) is right");
    else
        errors_.warning("overflow",
                        where + "N(t)." + wrong + " differs from an unbounded datapath (the device's wrap, kept)");
}

void Scoreboard::on_strobe(const Strobe& strobe) {
    if (!job_) {
        errors_.error("strobe-outside-line", "pin 34 strobed at " + strobe.time.to_string() + " with no line started");
        return;
    }
    // One reference step per strobe: the codes were computed by the clock before; the overflow
    // flags only when some block wrapped.
    ref::ReferenceNormal got;
    got.t = reference_->t();
    const std::array<ref::code_t, 3>& expected = reference_->codes();
    const int w = config_.arith.width;
    for (int i = 0; i < 3; ++i) got.code[i] = ref::wrap_signed(strobe.code[i], w);
    ++summary_.normals;
    if (got.code != expected) {
        ++summary_.mismatches;
        errors_.error("mismatch", "pixel t=" + std::to_string(got.t) + " at " + strobe.time.to_string() +
                                      ": pins 24-26 = " + codes(got.code, w) + ", reference = " + codes(expected, w));
    }
    if (reference_->wrapped()) {
        const ref::ReferenceNormal flagged = reference_->output();
        check_overflow(flagged);
        got.overflow = flagged.overflow;
    }
    reference_->clock();
    // The strobe's row, as make_record would make it: the error against the slerp, computed once
    // for the summary and the record.
    const ref::PixelRow row = ref::make_row(config_, job_->setup, got);
    if (row.in_line) {
        summary_.max_angle_deg = std::max(summary_.max_angle_deg, row.error.angle_deg);
        summary_.max_lsb = std::max(summary_.max_lsb, row.error.max_lsb);
        summary_.max_norm_error = std::max(summary_.max_norm_error, std::fabs(row.error.norm_error));
    }
    if (!keep_records_) return;
    if (current_.summarised) current_.stats.add(row);
    else current_.rows.push_back(row);
}

void Scoreboard::end_line(LineEnd) {
    if (!job_) return;
    ++summary_.lines;
    if (keep_records_) {
        records_.push_back(std::move(current_));
        current_ = {};
    }
    job_.reset();
    reference_.reset();
}

}  // namespace normgen::tb
