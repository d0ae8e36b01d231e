// `normgen sweep`: the bit-width exploration (docs/exploration.md). Runs a grid of
// forms x widths x lines through the reference arithmetic, no simulation kernel, on all cores.
#include <iostream>

#include "app/common/command_line.hpp"
#include "app/common/device_options.hpp"
#include "app/common/device_request.hpp"
#include "app/common/field_text.hpp"
#include <normgen/explore/form_registry.hpp>
#include <normgen/explore/sweep_grid.hpp>
#include "app/sweep/session.hpp"

namespace normgen::cli {

namespace {
void add_options(CommandLine& c) {
    const std::string widths = std::to_string(ref::min_width) + ".." + std::to_string(ref::max_width);
    c.value("--forms", "LIST", explore::listed_forms_help + " (default " + explore::default_sweep_forms + ")");
    c.value(
        "--variant", "V",
        "corrected or patent: the defaults of --rounding and --carry-in, as in run (default corrected: nearest, 1; patent: truncate, 0)");
    c.value("--widths", "LIST",
            "W, normal registers, bits, " + widths + " (default " + std::to_string(tb::width_option.fallback) +
                ", as run)");
    c.value("--cos-widths", "LIST",
            "C, register 13 / k register / table entries, bits, " + widths + " (default " +
                std::to_string(tb::cos_width_option.fallback) + ")");
    c.value("--rounding", "LIST", "truncate, nearest (default: the variant's)");
    c.value("--carry-in", "LIST", "0 (patent literal), 1 (corrected) (default: the variant's)");
    c.value("--pixels", "LIST",
            "n, pixels per line, 3.." + std::to_string(explore::max_sweep_pixels) + " (default 256)");
    c.value("--psi-deg", "LIST",
            "angle between N_A and N_B, degrees, 0.." + tb::real_text(explore::max_psi_deg) + " (default 45)");
    c.value("--random-pairs", "K",
            "instead of --psi-deg: K seeded random unit pairs, 1.." + std::to_string(explore::max_random_pairs));
    c.value("--lines", "FILE",
            "instead of --psi-deg: one line per row, 'ax,ay,az bx,by,bz', # comments (psi_deg is then measured)");
    c.value("--seed", "S", "first pair's seed (pair k uses S + k), 0..2^62 (default 1)");
    c.value("--threshold-shade8", "X", "error for first_pixel_over_threshold, 8-bit shade LSB (default 0.5)");
    c.value("--threads", "N", "worker threads, 1..256 (default: all cores)");
    c.value(
        "--shard", "K/N",
        "only the K-th of N slices of the rows, 1 <= K <= N: shards 1..N concatenated are the unsharded rows (tools/cluster_sweep.py runs them)");
    c.value("--csv", "FILE", "summary CSV (default: standard output)");
    c.value("--per-pixel-csv", "FILE", "also one row per pixel of every grid point (small grids only)");
    c.flag("--no-progress", "no progress lines on standard error");
}

}  // namespace

int command_sweep(const Args& args) {
    CommandLine o("normgen sweep",
                  "Measures the accuracy and cost of the patent's recurrence and of the prior art over a grid of\n"
                  "bit widths and lines; one CSV row per grid point (columns: docs/exploration.md).\n"
                  "Lists are comma-separated; integer lists also take ranges A..B and A..B:STEP.");
    add_options(o);
    add_setup_options(o);
    if (const auto done = o.parse(args)) return *done;
    tb::sweep_session(tb::sweep_request(o, command_text("normgen sweep", args)), std::cout);
    return 0;
}

}  // namespace normgen::cli
