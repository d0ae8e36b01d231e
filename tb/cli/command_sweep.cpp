// `normgen sweep`: the bit-width exploration of issue 5 (docs/exploration.md). Runs a grid of
// forms x widths x lines through the reference arithmetic, no simulation kernel, on all cores.
#include <cstdio>
#include <iostream>
#include <sstream>
#include <thread>

#include "commands.hpp"
#include "device_config.hpp"
#include "form_registry.hpp"
#include "input_error.hpp"
#include "list_parse.hpp"
#include "command_line.hpp"
#include "output_set.hpp"
#include "sweep_csv.hpp"
#include "sweep_shard.hpp"

namespace normgen::cli {

namespace {
void add_options(CommandLine& c) {
    c.value("--forms", "LIST", "patent, feedback, reinsch, reinsch-scaled:G, restart:K, lyon, deering:T, linear-renorm, slerp (default patent)");
    c.value("--variant", "V", "corrected or patent: the defaults of --rounding and --carry-in, as in run (default corrected: nearest, 1; patent: truncate, 0)");
    c.value("--widths", "LIST", "W, normal registers, bits, 6..48 (default 24, as run)");
    c.value("--cos-widths", "LIST", "C, register 13 / k register / table entries, bits, 6..48 (default 24)");
    c.value("--rounding", "LIST", "truncate, nearest (default: the variant's)");
    c.value("--carry-in", "LIST", "0 (patent literal), 1 (corrected) (default: the variant's)");
    c.value("--pixels", "LIST", "n, pixels per line, 3..1048576 (default 256)");
    c.value("--psi-deg", "LIST", "angle between N_A and N_B, degrees, 0..179.9 (default 45)");
    c.value("--random-pairs", "K", "instead of --psi-deg: K seeded random unit pairs, 1..1000000");
    c.value("--lines", "FILE", "instead of --psi-deg: one line per row, 'ax,ay,az bx,by,bz', # comments (psi_deg is then measured)");
    c.value("--seed", "S", "first pair's seed (pair k uses S + k), 0..2^62 (default 1)");
    c.value("--threshold-shade8", "X", "error for first_pixel_over_threshold, 8-bit shade LSB (default 0.5)");
    c.value("--threads", "N", "worker threads, 1..256 (default: all cores)");
    c.value("--shard", "K/N", "only the K-th of N slices of the rows, 1 <= K <= N: shards 1..N concatenated are the unsharded rows (tools/cluster_sweep.py runs them)");
    c.value("--csv", "FILE", "summary CSV (default: standard output)");
    c.value("--per-pixel-csv", "FILE", "also one row per pixel of every grid point (small grids only)");
    c.flag("--no-progress", "no progress lines on standard error");
}

constexpr long long max_per_pixel_rows = 5000000;

struct SweepRequest {
    explore::SweepGrid grid;
    int threads = 1;
    bool progress = true;
    explore::Shard shard;
};

template <typename T>
std::vector<T> int_list(const CommandLine& o, const std::string& name, const std::string& fallback, long long min, long long max) {
    std::vector<T> values;
    for (const long long v : explore::parse_int_list(o.text(name, fallback), name, min, max)) values.push_back(static_cast<T>(v));
    return values;
}

SweepRequest parse_request(const CommandLine& o) {
    SweepRequest r;
    explore::SweepGrid& g = r.grid;
    g.forms = explore::parse_forms(o.text("--forms", "patent"));
    // The same defaults as run: the variant's preset (DeviceConfig::preset).
    const std::string variant = o.text("--variant", "corrected");
    if (variant != "corrected" && variant != "patent")
        throw InputError("--variant must be corrected or patent, got '" + variant + "'");
    const ref::ArithConfig preset = DeviceConfig::preset(variant).arith;
    g.widths = int_list<int>(o, "--widths", std::to_string(preset.width), ref::min_width, ref::max_width);
    g.cos_widths = int_list<int>(o, "--cos-widths", std::to_string(preset.cos_width), ref::min_width, ref::max_width);
    g.roundings.clear();
    for (const std::string& name : explore::split_list(o.text("--rounding", ref::to_string(preset.rounding)), "--rounding"))
        g.roundings.push_back(ref::parse_rounding(name));
    g.carry_ins = int_list<int>(o, "--carry-in", std::to_string(preset.carry_in), 0, 1);
    g.pixels = int_list<long long>(o, "--pixels", "256", 3, explore::max_sweep_pixels);
    if (o.has("--psi-deg") + o.has("--random-pairs") + o.has("--lines") > 1)
        throw InputError("--psi-deg, --random-pairs and --lines exclude each other: give one");
    if (auto path = o.value("--lines")) g.file_lines = explore::read_line_file(*path, "--lines");
    if (o.has("--seed") && !o.has("--random-pairs")) throw InputError("--seed needs --random-pairs");
    g.psi_deg = explore::parse_real_list(o.text("--psi-deg", "45"), "--psi-deg", 0, explore::max_psi_deg);
    g.random_pairs = o.integer("--random-pairs", 0, 1, explore::max_random_pairs);
    g.seed = static_cast<std::uint64_t>(o.integer("--seed", 1, 0, 1LL << 62));
    g.threshold_shade8 = o.real("--threshold-shade8", 0.5, 0, 1e9);
    const long long cores = std::max(1u, std::thread::hardware_concurrency());
    r.threads = static_cast<int>(o.integer("--threads", std::min(cores, 256LL), 1, 256));
    r.progress = !o.flag("--no-progress");
    if (auto shard = o.value("--shard")) r.shard = explore::parse_shard(*shard);
    return r;
}

void print_progress(const explore::SweepProgress& p) {
    std::fprintf(stderr, "normgen sweep: %lld/%lld grid points (%.0f%%), %.1f s, %.3g normals/s\n", p.points_done,
                 p.points_total, 100.0 * static_cast<double>(p.points_done) / static_cast<double>(p.points_total),
                 p.seconds, static_cast<double>(p.normals_done) / p.seconds);
}

std::string command_line(const Args& args) {
    std::string line = "normgen sweep";
    for (const auto& a : args) line += " " + a;
    return line;
}
}  // namespace

int command_sweep(const Args& args) {
    CommandLine o("normgen sweep",
                  "Measures the accuracy and cost of the patent's recurrence and of the prior art over a grid of\n"
                  "bit widths and lines; one CSV row per grid point (columns: docs/exploration.md).\n"
                  "Lists are comma-separated; integer lists also take ranges A..B and A..B:STEP.");
    add_options(o);
    if (const auto done = o.parse(args)) return *done;
    const SweepRequest request = parse_request(o);
    // Every limit from the grid's counts, before a line is built.
    const auto points = explore::make_form_points(request.grid);
    const explore::ShardPlan plan = explore::plan_shard(request.grid, points, request.shard);
    const bool per_pixel = o.has("--per-pixel-csv");
    if (per_pixel) {
        long double rows = 0;
        for (const long long n : request.grid.pixels)
            rows += static_cast<long double>(n) * static_cast<long double>(plan.grid_points / request.grid.pixels.size());
        if (rows > max_per_pixel_rows)
            throw InputError("--per-pixel-csv: the grid has " + std::to_string(static_cast<long long>(rows)) +
                             " pixel rows, more than " + std::to_string(max_per_pixel_rows) + ": narrow the grid");
    }
    // Open the outputs before the work, so an unwritable or clashing path fails at once.
    output::OutputSet outputs;
    output::AtomicFile* csv = o.has("--csv") ? &outputs.add(*o.value("--csv"), "--csv") : nullptr;
    output::AtomicFile* pixel_csv =
        per_pixel ? &outputs.add(*o.value("--per-pixel-csv"), "--per-pixel-csv") : nullptr;
    const auto lines = explore::make_lines(request.grid);

    explore::SweepOptions options;
    options.threads = request.threads;
    options.trace_pixels = per_pixel;
    options.threshold_shade8 = request.grid.threshold_shade8;
    if (request.progress) options.progress = print_progress;
    const auto start = std::chrono::steady_clock::now();
    const auto results = explore::run_sweep_range(lines, points, plan.range, options);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    std::ostringstream threshold;
    threshold << request.grid.threshold_shade8;
    const explore::HeaderKeys keys = {{"command", command_line(args)},
                                      {"threshold_shade8_lsb", threshold.str()},
                                      {"shade8_lsb", "255*|N-ideal| (worst case of N.L over unit L)"}};
    explore::write_summary_csv(csv ? csv->stream() : std::cout, lines, points, results, keys, plan.range.begin);
    if (pixel_csv) explore::write_per_pixel_csv(pixel_csv->stream(), lines, points, results, keys, plan.range.begin);
    outputs.commit();
    if (request.progress) {
        const long long normals = explore::count_normals(lines, plan.range);
        std::fprintf(stderr, "normgen sweep: %lld grid points, %lld normals in %.2f s on %d threads (%.3g normals/s)\n",
                     plan.range.size(), normals, seconds, request.threads, static_cast<double>(normals) / seconds);
    }
    return 0;
}

}  // namespace normgen::cli
