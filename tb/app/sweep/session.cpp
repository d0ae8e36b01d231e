#include "app/sweep/session.hpp"

#include <chrono>
#include <cstdio>
#include <sstream>

#include "app/common/device_request.hpp"
#include "app/sweep/grid_options.hpp"
#include <normgen/explore/form_registry.hpp>
#include <normgen/ref/input_error.hpp>
#include "output/output_set.hpp"
#include <normgen/explore/sweep_csv.hpp>

namespace normgen::tb {

SweepRequest sweep_request(const SweepCommandOptions& o, const std::string& command_line) {
    SweepRequest r;
    r.setup_guard_bits = setup_guard_bits(o.sweep.setup);
    r.grid = sweep_grid_of(o.sweep);
    r.threads = sweep_threads(o.sweep);
    r.progress = !o.no_progress;
    r.shard = sweep_shard_of(o.sweep);
    r.command_line = command_line;
    if (o.csv) r.csv = NamedFile{*o.csv, "--csv"};
    if (o.per_pixel_csv) r.per_pixel_csv = NamedFile{*o.per_pixel_csv, "--per-pixel-csv"};
    return r;
}

namespace {
constexpr long long max_per_pixel_rows = 5000000;

void print_progress(const explore::SweepProgress& p) {
    std::fprintf(stderr, "normgen sweep: %lld/%lld grid points (%.0f%%), %.1f s, %.3g normals/s\n", p.points_done,
                 p.points_total, 100.0 * static_cast<double>(p.points_done) / static_cast<double>(p.points_total),
                 p.seconds, static_cast<double>(p.normals_done) / p.seconds);
}
}  // namespace

void sweep_session(const SweepRequest& request, std::ostream& out) {
    output::announce_written_files(request.progress);  // --no-progress: no "wrote FILE" lines either
    // Every limit from the grid's counts, before a line is built.
    const auto points = explore::make_form_points(request.grid);
    const explore::ShardPlan plan = explore::plan_shard(request.grid, points, request.shard);
    const bool per_pixel = request.per_pixel_csv.has_value();
    if (per_pixel) {
        long double rows = 0;
        for (const long long n : request.grid.pixels)
            rows +=
                static_cast<long double>(n) * static_cast<long double>(plan.grid_points / request.grid.pixels.size());
        if (rows > max_per_pixel_rows)
            throw InputError(request.per_pixel_csv->name + ": the grid has " +
                             std::to_string(static_cast<long long>(rows)) + " pixel rows, more than " +
                             std::to_string(max_per_pixel_rows) + ": narrow the grid");
    }
    // Open the outputs before the work, so an unwritable or clashing path fails at once.
    output::OutputSet outputs;
    output::AtomicFile* csv = request.csv ? &outputs.add(request.csv->path, request.csv->name) : nullptr;
    output::AtomicFile* pixel_csv =
        per_pixel ? &outputs.add(request.per_pixel_csv->path, request.per_pixel_csv->name) : nullptr;
    const auto lines = explore::make_lines(request.grid);

    explore::SweepOptions options;
    options.threads = request.threads;
    options.trace_pixels = per_pixel;
    options.threshold_shade8 = request.grid.threshold_shade8;
    options.setup_guard_bits = request.setup_guard_bits;
    if (request.progress) options.progress = print_progress;
    const auto start = std::chrono::steady_clock::now();
    const auto results = explore::run_sweep_range(lines, points, plan.range, options);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    std::ostringstream threshold;
    threshold << request.grid.threshold_shade8;
    explore::HeaderKeys keys = {{"command", request.command_line},
                                {"threshold_shade8_lsb", threshold.str()},
                                {"shade8_lsb", "255*|N-ideal| (worst case of N.L over unit L)"}};
    if (request.setup_guard_bits != ref::setup_exact) {  // --setup device (docs/setup-unit.md)
        keys.push_back({"setup", "device"});
        keys.push_back({"setup_guard_bits", request.setup_guard_bits == ref::setup_auto_guard_bits
                                                ? std::string("auto")
                                                : std::to_string(request.setup_guard_bits)});
    }
    explore::write_summary_csv(csv ? csv->stream() : out, lines, points, results, keys, plan.range.begin);
    if (pixel_csv) explore::write_per_pixel_csv(pixel_csv->stream(), lines, points, results, keys, plan.range.begin);
    outputs.commit();
    if (request.progress) {
        const long long normals = explore::count_normals(lines, plan.range);
        std::fprintf(stderr, "normgen sweep: %lld grid points, %lld normals in %.2f s on %d threads (%.3g normals/s)\n",
                     plan.range.size(), normals, seconds, request.threads, static_cast<double>(normals) / seconds);
    }
}

}  // namespace normgen::tb
