// `normgen sweep`: the bit-width exploration of issue 5 (docs/exploration.md). Runs a grid of
// forms x widths x lines through the reference arithmetic, no simulation kernel, on all cores.
#include <iostream>
#include <thread>

#include "command_line.hpp"
#include "device_config.hpp"
#include "form_registry.hpp"
#include "input_error.hpp"
#include "list_parse.hpp"
#include "output_set.hpp"
#include "sweep_session.hpp"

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

template <typename T>
std::vector<T> int_list(const CommandLine& o, const std::string& name, const std::string& fallback, long long min, long long max) {
    std::vector<T> values;
    for (const long long v : explore::parse_int_list(o.text(name, fallback), name, min, max)) values.push_back(static_cast<T>(v));
    return values;
}

tb::SweepJob parse_request(const CommandLine& o) {
    tb::SweepJob r;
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
    tb::SweepJob job = parse_request(o);
    job.command_line = command_line(args);
    if (o.has("--csv")) job.csv = tb::NamedFile{*o.value("--csv"), "--csv"};
    if (o.has("--per-pixel-csv")) job.per_pixel_csv = tb::NamedFile{*o.value("--per-pixel-csv"), "--per-pixel-csv"};
    output::announce_written_files(job.progress);
    tb::sweep_session(job, std::cout);
    return 0;
}

}  // namespace normgen::cli
