#include <normgen/explore/sweep_shard.hpp>

#include <algorithm>
#include <chrono>
#include <iterator>

#include <normgen/ref/input_error.hpp>

namespace normgen::explore {

namespace {
// A decimal number up to max_shards, or -1: digits only, so "+1", " 1" and "1e3" are malformed.
long long shard_number(const std::string& text) {
    if (text.empty() || text.size() > 8 ||
        !std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; }))
        return -1;
    return std::stoll(text);
}
}  // namespace

Shard parse_shard(const std::string& text) {
    const std::size_t slash = text.find('/');
    const long long k = slash == std::string::npos ? -1 : shard_number(text.substr(0, slash));
    const long long n = slash == std::string::npos ? -1 : shard_number(text.substr(slash + 1));
    if (k < 1 || n < k || n > max_shards)
        throw FieldError({"shard"}, "shard must be K/N with integers 1 <= K <= N <= " + std::to_string(max_shards) +
                                        ", got '" + text + "'");
    return {k, n};
}

GridRange shard_range(const Shard& shard, long long grid_points) {
    // floor(j T / N) without the product j T, which can overflow: j (T / N) + j (T % N) / N, j <= N.
    const auto cut = [&](long long j) {
        return j * (grid_points / shard.count) + j * (grid_points % shard.count) / shard.count;
    };
    return {cut(shard.index - 1), cut(shard.index)};
}

ShardPlan plan_shard(const SweepGrid& grid, const std::vector<FormPoint>& points, const Shard& shard) {
    if (shard.count == 1) {
        const long long total = count_grid_points(grid, points);
        return {total, {0, total}};
    }
    const long long lines = count_lines(grid);
    if (lines > max_grid_points)
        throw FieldError({"pixels", "psi_deg", "random_pairs", "lines"},
                         "narrow pixels, psi_deg, random_pairs or lines: the grid has " + std::to_string(lines) +
                             " lines, more than " + std::to_string(max_grid_points) + " (every shard builds them all)");
    // At most 1e7 lines times a points vector in memory: well inside long long.
    const long long total = lines * static_cast<long long>(points.size());
    const GridRange range = shard_range(shard, total);
    if (range.size() > max_grid_points)
        throw FieldError({"shard"}, "shard " + std::to_string(shard.index) + "/" + std::to_string(shard.count) +
                                        " has " + std::to_string(range.size()) + " of the grid's " +
                                        std::to_string(total) + " points, more than " +
                                        std::to_string(max_grid_points) + ": use at least " +
                                        std::to_string((total + max_grid_points - 1) / max_grid_points) + " shards");
    return {total, range};
}

long long count_normals(const std::vector<LinePoint>& lines, const GridRange& range) {
    long long normals = 0;
    for (long long i = range.begin; i < range.end; ++i)
        normals += lines[static_cast<std::size_t>(i) % lines.size()].pixels;
    return normals;
}

std::vector<SweepResult> run_sweep_range(const std::vector<LinePoint>& lines, const std::vector<FormPoint>& points,
                                         const GridRange& range, const SweepOptions& options) {
    const long long line_count = static_cast<long long>(lines.size());
    std::vector<SweepResult> results;
    results.reserve(static_cast<std::size_t>(range.size()));
    const auto start = std::chrono::steady_clock::now();
    SweepProgress before;  // of the blocks already run
    // A range of point-major indices is at most three blocks, each a run_sweep over consecutive
    // points and lines: the last lines of its first point, whole points, the first lines of its last.
    for (long long i = range.begin; i < range.end;) {
        const long long point = i / line_count, line = i % line_count, left = range.end - i;
        const bool whole_points = line == 0 && left >= line_count;
        const long long point_end = whole_points ? point + left / line_count : point + 1;
        const long long line_end = whole_points ? line_count : std::min(line_count, line + left);
        std::vector<LinePoint> slice;
        if (!whole_points) slice.assign(lines.begin() + line, lines.begin() + line_end);
        const std::vector<FormPoint> block_points(points.begin() + point, points.begin() + point_end);

        SweepOptions block = options;
        if (options.progress)
            block.progress = [&](SweepProgress p) {
                p.points_done += before.points_done;
                p.points_total = range.size();
                p.normals_done += before.normals_done;
                p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
                options.progress(p);
            };
        auto part = run_sweep(whole_points ? lines : slice, block_points, block);
        const GridRange done{i, i + static_cast<long long>(part.size())};
        before.points_done += done.size();
        before.normals_done += count_normals(lines, done);
        std::move(part.begin(), part.end(), std::back_inserter(results));
        i = done.end;
    }
    return results;
}

}  // namespace normgen::explore
