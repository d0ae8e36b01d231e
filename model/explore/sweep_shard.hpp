#pragma once
// `normgen sweep --shard K/N`: the grid split into N contiguous ranges of grid-point indices in
// CSV order (index = point * lines + line), so shards 1..N concatenated are the rows of the
// unsharded sweep, whatever machine runs each. Sharded, the point limit applies to one shard:
// that is what one process holds in memory.
#include <string>
#include <vector>

#include <normgen/explore/sweep.hpp>

namespace normgen::explore {

constexpr long long max_shards = max_grid_points;

struct Shard {
    long long index = 1, count = 1;  // K of N, 1-based
};

// "K/N" in decimal digits with 1 <= K <= N <= max_shards; anything else is a FieldError (shard).
Shard parse_shard(const std::string& text);

// Grid-point indices [begin, end) in CSV order.
struct GridRange {
    long long begin = 0, end = 0;
    long long size() const { return end - begin; }
};

// Shard K of N over T points: [floor((K-1) T / N), floor(K T / N)). Sizes differ by at most one;
// with N > T some shards are empty.
GridRange shard_range(const Shard& shard, long long grid_points);

struct ShardPlan {
    long long grid_points = 0;  // the whole grid
    GridRange range;            // this shard's part of it
};

// Counts the grid and checks its limits before anything is built: unsharded, count_grid_points;
// sharded, at most max_grid_points lines (every shard builds them all) and shard points.
ShardPlan plan_shard(const SweepGrid& grid, const std::vector<FormPoint>& points, const Shard& shard);

// Normals the grid points of `range` produce.
long long count_normals(const std::vector<LinePoint>& lines, const GridRange& range);

// run_sweep over the grid points of `range` only: result k is that of index range.begin + k.
// Progress counts the range.
std::vector<SweepResult> run_sweep_range(const std::vector<LinePoint>& lines, const std::vector<FormPoint>& points,
                                         const GridRange& range, const SweepOptions& options);

}  // namespace normgen::explore
