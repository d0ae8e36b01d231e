// `normgen widths`: which W and C for a device drawing spans of up to n pixels at a target
// accuracy (docs/error-bound.md, docs/exploration.md "Certified widths"). For each form, n and
// target: the cheapest configuration whose proven bound meets the target (certified) and the
// cheapest the adversarial search cannot break (unbroken). Its options are typed: CLI11 binds
// them to a tb::WidthsOptions.
#include <iostream>

#include "app/common/command_line.hpp"
#include "app/common/field_text.hpp"
#include "app/widths/session.hpp"

namespace normgen::cli {

int command_widths(const Args& args) {
    tb::WidthsOptions r;
    CLI::App app{
        "For each form, pixel count n and target: the cheapest configuration (datapath and set-up unit)\n"
        "whose proven error bound meets the target on every span of --min-pixels..n pixels (kind\n"
        "certified) and the cheapest one the adversarial search cannot break (kind unbroken). A table\n"
        "on standard output; one CSV row per (form, pixels, target, kind) with --csv; columns:\n"
        "docs/exploration.md.",
        "normgen widths"};
    curate_help(app, "normgen widths");
    app.add_option("--pixels", r.pixels,
                   "n, pixels per line: a list, ranges A..B[:STEP], 3.." + std::to_string(tb::max_widths_pixels))
        ->required()
        ->option_text("N[,...]");
    app.add_option(
           "--target-shade8", r.target_shade8,
           "largest error 255|N - ideal| allowed, 8-bit shade LSB, in [1e-9, 255]: a list, one answer each (default 0.5)")
        ->option_text("S[,...]");
    app.add_option("--target-deg", r.target_deg,
                   "largest angle to the ideal allowed, degrees, in [1e-12, 180] (also): a list")
        ->option_text("DEG[,...]");
    app.add_option("--min-pixels", r.min_pixels, "answers hold for every span from this length to n, 3..n")
        ->option_text("M")
        ->check(integer_in("--min-pixels", 3, tb::max_widths_pixels))
        ->capture_default_str();
    app.add_option(
           "--setup-error-lsb", r.setup_error_lsb,
           "the set-up unit delivers every loaded code within this many LSB, 0.5..4 (0.5: correctly rounded, 1: faithful)")
        ->option_text("E")
        ->check(number_in("--setup-error-lsb", 0.5, 4.0))
        ->capture_default_str();
    app.add_option("--forms", r.forms, "forms, as in normgen sweep")->option_text("FORM[,...]")->capture_default_str();
    app.add_option("--psi-min-deg", r.psi_min_deg,
                   "lines with psi from this angle, degrees, 0.." + tb::real_text(explore::max_psi_deg))
        ->option_text("DEG")
        ->check(number_in("--psi-min-deg", 0.0, explore::max_psi_deg))
        ->capture_default_str();
    app.add_option("--psi-max-deg", r.psi_max_deg,
                   "lines with psi up to this angle, degrees, 0.." + tb::real_text(explore::max_psi_deg))
        ->option_text("DEG")
        ->check(number_in("--psi-max-deg", 0.0, explore::max_psi_deg))
        ->capture_default_str();
    app.add_option(
           "--objective", r.objective,
           "which answer: area (lowest total GE), rate (most normals/s), area-per-rate (lowest GE per normal/s)")
        ->option_text("area|rate|area-per-rate")
        ->capture_default_str();
    app.add_option("--csv", r.csv,
                   "the CSV into this file; - : the CSV alone on standard output (default: a table there)")
        ->option_text("FILE");
    app.add_option("--threads", r.threads, "search threads, 1..256 (default: all cores)")
        ->option_text("T")
        ->check(integer_in("--threads", 1, 256));
    app.add_option("--seed", r.seed, "seed of the random small-psi lines")
        ->option_text("SEED")
        ->check(integer_in("--seed", 0, 1LL << 62))
        ->capture_default_str();
    app.add_flag("--no-progress", r.no_progress, "no progress lines on standard error");
    if (const auto done = parse(app, args)) return *done;
    tb::widths_session(tb::widths_request(r, command_text("normgen widths", args)), std::cout);
    return 0;
}

}  // namespace normgen::cli
