// `normgen widths`: which W and C for n pixels at a target accuracy (docs/error-bound.md,
// docs/exploration.md "Certified widths"). For each form and n: the cheapest configuration whose
// proven bound meets the target (certified) and the cheapest the adversarial search cannot
// break (unbroken). Its options are typed: CLI11 binds them to a tb::WidthsRequest.
#include <iostream>

#include "command_line.hpp"
#include "widths_session.hpp"

namespace normgen::cli {

int command_widths(const Args& args) {
    tb::WidthsRequest r;
    CLI::App app{"For each form and pixel count: the cheapest configuration whose proven error bound meets the\n"
                 "target (kind certified) and the cheapest one the adversarial search cannot break (kind\n"
                 "unbroken). One CSV row per (form, pixels, kind); columns: docs/exploration.md.",
                 "widths"};
    app.add_option("--pixels", r.pixels, "n, pixels per line: a list, ranges A..B[:STEP], 3.." + std::to_string(tb::max_widths_pixels))
        ->required();
    app.add_option("--target-shade8", r.target_shade8, "largest error 255|N - ideal| allowed, 8-bit shade LSB")
        ->check(number_in("--target-shade8", 1e-9, 255.0))
        ->capture_default_str();
    app.add_option("--target-deg", r.target_deg, "largest angle to the ideal allowed, degrees (also)")->check(number_in("--target-deg", 1e-12, 180.0));
    app.add_option("--forms", r.forms, "forms, as in normgen sweep")->capture_default_str();
    app.add_option("--psi-min-deg", r.psi_min_deg, "lines with psi from this angle")->check(number_in("--psi-min-deg", 0.0, explore::max_psi_deg))
        ->capture_default_str();
    app.add_option("--psi-max-deg", r.psi_max_deg, "lines with psi up to this angle")->check(number_in("--psi-max-deg", 0.0, explore::max_psi_deg))
        ->capture_default_str();
    app.add_option("--csv", r.csv, "the CSV (default: standard output)");
    app.add_option("--threads", r.threads, "search threads (default: all cores)")->check(integer_in("--threads", 1, 256));
    app.add_option("--seed", r.seed, "seed of the random small-psi lines")->check(integer_in("--seed", 0, 1LL << 62))->capture_default_str();
    app.add_flag("--no-progress", r.no_progress, "no progress lines on standard error");
    if (const auto done = parse(app, args)) return *done;
    tb::widths_session(tb::widths_job(r, command_text("normgen widths", args)), std::cout);
    return 0;
}

}  // namespace normgen::cli
