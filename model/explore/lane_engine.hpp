#pragma once
// The sweep's lane engine (docs/performance.md): the patent's recurrence for up to lane_count
// configurations of one line at once, the lanes side by side in arrays (SoA) so that the
// compiler vectorises the metrics across them. Bit-exact to PatentForm::run into LineMetrics
// (test LaneEngine.*): the same 64-bit step as ref::CodeStep, the same floating-point
// expressions in the same order per lane, the angle from the same angle_squared.hpp.
#include <normgen/explore/sweep_grid.hpp>

namespace normgen::explore {

constexpr int lane_count = 8;

// The lane engine computes this point: the patent form, whose step fits 64 bits (W + C <= 61).
bool lane_eligible(const FormPoint& point);

// The instruction set of the lanes: the best the processor has (chosen at run time), or one
// of them (the tests check each; one the processor lacks falls back to the best it has).
enum class LaneIsa { best, baseline, avx2, avx512 };
LaneIsa best_lane_isa();

// out[k] = the summary run_point gives for points[k] on `line` (no per-pixel trace), for
// k < count <= lane_count; every point lane_eligible.
void run_patent_lanes(const LineInput& line, const FormPoint* const* points, int count, double threshold_shade8,
                      LineSummary* out, LaneIsa isa = LaneIsa::best);

}  // namespace normgen::explore
