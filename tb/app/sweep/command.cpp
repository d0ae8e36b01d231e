// `normgen sweep`: the bit-width exploration (docs/exploration.md). Runs a grid of
// forms x widths x lines through the reference arithmetic, no simulation kernel, on all cores.
#include <iostream>

#include "app/sweep/session.hpp"

namespace normgen::cli {

namespace {
const TextOption csv_option{"--csv", "FILE", "summary CSV (default: standard output)"};
const TextOption per_pixel_csv_option{"--per-pixel-csv", "FILE",
                                      "also one row per pixel of every grid point (small grids only)"};
const FlagOption no_progress_option{"--no-progress", "no progress lines on standard error"};
}  // namespace

int command_sweep(const Args& args) {
    Command c("normgen sweep",
              "Measures the accuracy and cost of the patent's recurrence and of the prior art over a grid of\n"
              "bit widths and lines; one CSV row per grid point (columns: docs/exploration.md).\n"
              "Lists are comma-separated; integer lists also take ranges A..B and A..B:STEP.");
    tb::SweepCommandOptions o;
    add_sweep_options(c, o.sweep);
    c.add(csv_option, o.csv);
    c.add(per_pixel_csv_option, o.per_pixel_csv);
    c.add(no_progress_option, o.no_progress);
    return c.run(args, [&] {
        tb::sweep_session(tb::sweep_request(o, command_text("normgen sweep", args)), std::cout);
        return 0;
    });
}

}  // namespace normgen::cli
