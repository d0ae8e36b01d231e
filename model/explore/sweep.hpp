#pragma once
// The sweep engine: every (line, configuration) of a grid through its form into LineMetrics, on
// N threads. Work is split by line so each thread computes a line's ideal slerp once and reuses
// it for every configuration it measures on that line.
#include <functional>
#include <vector>

#include <normgen/explore/sweep_grid.hpp>

namespace normgen::explore {

struct SweepResult {
    LineSummary summary;
    Cost cost;
    std::vector<PixelTrace> trace;  // per pixel, only when SweepOptions::trace_pixels
};

struct SweepProgress {
    long long points_done = 0, points_total = 0;
    long long normals_done = 0;
    double seconds = 0;
};

struct SweepOptions {
    int threads = 1;
    bool trace_pixels = false;
    bool lane_engine = true;  // the patent form's points through run_patent_lanes (same results; off: one by one)
    double threshold_shade8 = 0.5;
    // --setup: ref::setup_exact, or the set-up unit at these guard bits (ref::setup_auto_guard_bits:
    // each point's default); the lane engine takes only the exact set-up.
    int setup_guard_bits = ref::setup_exact;
    double progress_interval_s = 1.0;
    // Called from the calling thread; an exception it throws stops the workers and is rethrown.
    std::function<void(const SweepProgress&)> progress;
};

// Results in CSV order: index = point * lines.size() + line. Rethrows the first exception a
// worker raised.
std::vector<SweepResult> run_sweep(const std::vector<LinePoint>& lines, const std::vector<FormPoint>& points,
                                   const SweepOptions& options);

// One (line, configuration) on the calling thread: what a worker does, for tests and benchmarks.
SweepResult run_point(const LineInput& line, const FormPoint& point, double threshold_shade8, bool trace_pixels);

// The double-precision set-up of a line (its codes are for the default configuration).
ref::LineSetup line_setup(const LinePoint& line);

}  // namespace normgen::explore
