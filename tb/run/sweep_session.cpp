#include "sweep_session.hpp"

#include <chrono>
#include <cstdio>
#include <sstream>

#include "input_error.hpp"
#include "output_set.hpp"
#include "sweep_csv.hpp"

namespace normgen::tb {

namespace {
constexpr long long max_per_pixel_rows = 5000000;

void print_progress(const explore::SweepProgress& p) {
    std::fprintf(stderr, "normgen sweep: %lld/%lld grid points (%.0f%%), %.1f s, %.3g normals/s\n", p.points_done,
                 p.points_total, 100.0 * static_cast<double>(p.points_done) / static_cast<double>(p.points_total),
                 p.seconds, static_cast<double>(p.normals_done) / p.seconds);
}
}  // namespace

void sweep_session(const SweepJob& job, std::ostream& out) {
    // Every limit from the grid's counts, before a line is built.
    const auto points = explore::make_form_points(job.grid);
    const explore::ShardPlan plan = explore::plan_shard(job.grid, points, job.shard);
    const bool per_pixel = job.per_pixel_csv.has_value();
    if (per_pixel) {
        long double rows = 0;
        for (const long long n : job.grid.pixels)
            rows += static_cast<long double>(n) * static_cast<long double>(plan.grid_points / job.grid.pixels.size());
        if (rows > max_per_pixel_rows)
            throw InputError(job.per_pixel_csv->name + ": the grid has " + std::to_string(static_cast<long long>(rows)) +
                             " pixel rows, more than " + std::to_string(max_per_pixel_rows) + ": narrow the grid");
    }
    // Open the outputs before the work, so an unwritable or clashing path fails at once.
    output::OutputSet outputs;
    output::AtomicFile* csv = job.csv ? &outputs.add(job.csv->path, job.csv->name) : nullptr;
    output::AtomicFile* pixel_csv =
        per_pixel ? &outputs.add(job.per_pixel_csv->path, job.per_pixel_csv->name) : nullptr;
    const auto lines = explore::make_lines(job.grid);

    explore::SweepOptions options;
    options.threads = job.threads;
    options.trace_pixels = per_pixel;
    options.threshold_shade8 = job.grid.threshold_shade8;
    if (job.progress) options.progress = print_progress;
    const auto start = std::chrono::steady_clock::now();
    const auto results = explore::run_sweep_range(lines, points, plan.range, options);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    std::ostringstream threshold;
    threshold << job.grid.threshold_shade8;
    const explore::HeaderKeys keys = {{"command", job.command_line},
                                      {"threshold_shade8_lsb", threshold.str()},
                                      {"shade8_lsb", "255*|N-ideal| (worst case of N.L over unit L)"}};
    explore::write_summary_csv(csv ? csv->stream() : out, lines, points, results, keys, plan.range.begin);
    if (pixel_csv) explore::write_per_pixel_csv(pixel_csv->stream(), lines, points, results, keys, plan.range.begin);
    outputs.commit();
    if (job.progress) {
        const long long normals = explore::count_normals(lines, plan.range);
        std::fprintf(stderr, "normgen sweep: %lld grid points, %lld normals in %.2f s on %d threads (%.3g normals/s)\n",
                     plan.range.size(), normals, seconds, job.threads, static_cast<double>(normals) / seconds);
    }
}

}  // namespace normgen::tb
