#include "app/widths/request.hpp"

#include "app/common/device_options.hpp"
#include "app/common/field_text.hpp"
#include "app/common/threads.hpp"
#include <normgen/explore/form_registry.hpp>
#include <normgen/explore/list_parse.hpp>
#include <normgen/explore/sweep_grid.hpp>
#include <normgen/ref/input_error.hpp>

namespace normgen::cli {

namespace {
constexpr double min_target_shade8 = 1e-9, max_target_shade8 = 255, min_target_deg = 1e-12, max_target_deg = 180;
constexpr double min_setup_error_lsb = 0.5, max_setup_error_lsb = 4;

// The declarations, built on first use: the default form list is the model library's.
struct WidthsDeclarations {
    TextOption pixels{
        "--pixels", "N[,...]",
        "n, pixels per line: a list, ranges A..B[:STEP], 3.." + std::to_string(explore::max_widths_pixels)};
    TextOption target_shade8{"--target-shade8", "S[,...]",
                             "largest error 255|N - ideal| allowed, 8-bit shade LSB, in [" +
                                 tb::real_text(min_target_shade8) + ", " + tb::real_text(max_target_shade8) +
                                 "]: a list, one answer each",
                             "0.5"};
    TextOption target_deg{"--target-deg", "DEG[,...]",
                          "largest angle to the ideal allowed, degrees, in [" + tb::real_text(min_target_deg) + ", " +
                              tb::real_text(max_target_deg) + "] (also): a list"};
    IntegerOption min_pixels{"--min-pixels",
                             "M",
                             "answers hold for every span from this length to n (at most n)",
                             3,
                             explore::max_widths_pixels,
                             3};
    NumberOption setup_error_lsb{"--setup-error-lsb",
                                 "E",
                                 "the set-up unit delivers every loaded code within this many LSB (0.5: correctly "
                                 "rounded, 1: faithful)",
                                 min_setup_error_lsb,
                                 max_setup_error_lsb,
                                 tb::Lower::closed,
                                 0.5};
    TextOption forms{"--forms", "FORM[,...]", "forms, as in normgen sweep", explore::default_widths_forms};
    NumberOption psi_min_deg{
        "--psi-min-deg",   "DEG", "lines with psi from this angle, degrees", 0, explore::max_psi_deg,
        tb::Lower::closed, 0};
    NumberOption psi_max_deg{"--psi-max-deg",
                             "DEG",
                             "lines with psi up to this angle, degrees",
                             0,
                             explore::max_psi_deg,
                             tb::Lower::closed,
                             explore::max_psi_deg};
    TextOption objective{"--objective", "area|rate|area-per-rate",
                         "which answer: area (lowest total GE), rate (most normals/s), area-per-rate (lowest GE per "
                         "normal/s)",
                         "area"};
    IntegerOption seed{"--seed", "SEED", "seed of the random small-psi lines", 0, 1LL << 62, 1};
    TextOption csv{"--csv", "FILE",
                   "the CSV into this file; - : the CSV alone on standard output (default: a table there)"};
    FlagOption no_progress{"--no-progress", "no progress lines on standard error"};
};

const WidthsDeclarations& declared() {
    static const WidthsDeclarations d;
    return d;
}
}  // namespace

void add_widths_query_options(Command& c, tb::WidthsOptions& o) {
    const WidthsDeclarations& d = declared();
    c.add(d.pixels, o.pixels)->required();
    c.add(d.target_shade8, o.target_shade8);
    c.add(d.target_deg, o.target_deg);
    c.add(d.min_pixels, o.min_pixels);
    c.add(d.setup_error_lsb, o.setup_error_lsb);
    c.add(d.forms, o.forms);
    c.add(d.psi_min_deg, o.psi_min_deg);
    c.add(d.psi_max_deg, o.psi_max_deg);
    c.add(d.objective, o.objective);
    c.add(threads_option, o.threads);
    c.add(d.seed, o.seed);
}

void add_widths_output_options(Command& c, tb::WidthsOptions& o) {
    c.add(declared().csv, o.csv);
    c.add(declared().no_progress, o.no_progress);
}

}  // namespace normgen::cli

namespace normgen::tb {

namespace {
std::string list_text(const std::vector<explore::WidthTarget>& targets, bool degrees) {
    std::string text;
    for (const auto& t : targets) {
        const std::string item = degrees ? (t.degrees ? real_text(*t.degrees) : "") : real_text(t.shade8);
        if (item.empty() || text.find(item) != std::string::npos) continue;
        text += (text.empty() ? "" : ",") + item;
    }
    return text;
}
}  // namespace

WidthsRequest widths_request(const WidthsOptions& o, const std::string& command_line) {
    const cli::WidthsDeclarations& d = cli::declared();
    WidthsRequest request;
    request.psi_min_deg = d.psi_min_deg.read(o.psi_min_deg);
    request.psi_max_deg = d.psi_max_deg.read(o.psi_max_deg);
    if (request.psi_min_deg > request.psi_max_deg) throw InputError("--psi-min-deg must not exceed --psi-max-deg");
    request.min_pixels = d.min_pixels.read(o.min_pixels);
    request.pixels = explore::parse_int_list(o.pixels.value_or(""), "--pixels", 3, explore::max_widths_pixels);
    for (const long long n : request.pixels)
        if (request.min_pixels > n)
            throw InputError("--min-pixels " + std::to_string(request.min_pixels) + " exceeds --pixels " +
                             std::to_string(n));
    request.forms = explore::parse_forms(d.forms.read(o.forms));
    const std::vector<double> shades = explore::parse_real_list(
        d.target_shade8.read(o.target_shade8), "--target-shade8", cli::min_target_shade8, cli::max_target_shade8);
    std::vector<std::optional<double>> angles{std::nullopt};
    if (o.target_deg) {
        angles.clear();
        for (const double a :
             explore::parse_real_list(*o.target_deg, "--target-deg", cli::min_target_deg, cli::max_target_deg))
            angles.emplace_back(a);
    }
    for (const double shade : shades)
        for (const auto& angle : angles) request.targets.push_back({shade, angle});
    // The search's lines are at most n pixels long, per form and target: counted before any search.
    long double work = 0;
    for (const long long n : request.pixels)
        work += static_cast<long double>(n) * static_cast<long double>(request.forms.size()) *
                static_cast<long double>(request.targets.size());
    if (work > explore::max_widths_work)
        throw InputError("--pixels: the query has " + std::to_string(static_cast<long long>(work)) +
                         " pixels (the sum of n, times " + std::to_string(request.forms.size()) + " forms and " +
                         std::to_string(request.targets.size()) + " targets), more than " +
                         std::to_string(explore::max_widths_work) + ": narrow --pixels, --forms or the targets");
    request.objective = explore::parse_objective(d.objective.read(o.objective));
    request.setup_error_lsb = d.setup_error_lsb.read(o.setup_error_lsb);
    request.threads = static_cast<int>(o.threads.value_or(all_cores()));
    request.seed = static_cast<std::uint64_t>(d.seed.read(o.seed));
    request.progress = !o.no_progress;
    request.command_line = command_line;
    request.csv_on_stdout = o.csv == "-";
    if (o.csv && !o.csv->empty() && !request.csv_on_stdout) request.csv = NamedFile{*o.csv, "--csv"};
    return request;
}

explore::WidthsQuery widths_query(const WidthsRequest& request) {
    explore::WidthsQuery query{{},
                               request.pixels,
                               request.targets,
                               request.min_pixels,
                               {request.psi_min_deg, request.psi_max_deg},
                               request.setup_error_lsb,
                               request.threads,
                               request.seed,
                               request.objective};
    for (const auto& form : request.forms) query.forms.push_back(form.get());
    return query;
}

explore::HeaderKeys widths_header(const WidthsRequest& request) {
    std::string ranges;
    for (const long long n : request.pixels)
        ranges += (ranges.empty() ? "" : ",") + std::to_string(request.min_pixels) + ".." + std::to_string(n);
    explore::HeaderKeys keys = {
        {"command", request.command_line},
        {"target_shade8_lsb", list_text(request.targets, false)},
        {"psi_range_deg", real_text(request.psi_min_deg) + ".." + real_text(request.psi_max_deg)},
        {"pixels_range", ranges},
        {"setup_error_lsb", real_text(request.setup_error_lsb)},
        {"shade8_lsb", "255*|N-ideal| (worst case of N.L over unit L)"},
        {"certified",
         "bound_shade8_lsb is proven for every line of pixels_range and psi_range_deg (docs/error-bound.md)"},
        {"unbroken", "no line the adversarial search tried exceeds the target: evidence, not proof"}};
    if (request.targets.front().degrees) keys.emplace_back("target_deg", list_text(request.targets, true));
    if (request.objective != explore::Objective::area)
        keys.emplace_back("objective", explore::to_string(request.objective));
    return keys;
}

}  // namespace normgen::tb
