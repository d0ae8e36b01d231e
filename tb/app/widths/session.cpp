#include "app/widths/session.hpp"

#include <chrono>
#include <cstdio>
#include <unistd.h>

#include "app/common/field_text.hpp"
#include <normgen/explore/form_registry.hpp>
#include <normgen/ref/input_error.hpp>
#include <normgen/explore/list_parse.hpp>
#include "output/output_set.hpp"
#include <normgen/explore/widths_csv.hpp>
#include <normgen/explore/widths_query.hpp>
#include <normgen/explore/widths_table.hpp>

namespace normgen::tb {

WidthsRequest widths_request(const WidthsOptions& r, const std::string& command_line) {
    if (r.psi_min_deg > r.psi_max_deg) throw InputError("--psi-min-deg must not exceed --psi-max-deg");
    WidthsRequest request;
    request.pixels = explore::parse_int_list(r.pixels, "--pixels", 3, max_widths_pixels);
    for (const long long n : request.pixels)
        if (r.min_pixels > n)
            throw InputError("--min-pixels " + std::to_string(r.min_pixels) + " exceeds --pixels " + std::to_string(n));
    request.forms = explore::parse_forms(r.forms);
    const std::vector<double> shades = explore::parse_real_list(r.target_shade8, "--target-shade8", 1e-9, 255);
    std::vector<std::optional<double>> angles{std::nullopt};
    if (r.target_deg) {
        angles.clear();
        for (const double a : explore::parse_real_list(*r.target_deg, "--target-deg", 1e-12, 180))
            angles.emplace_back(a);
    }
    for (const double shade : shades)
        for (const auto& angle : angles) request.targets.push_back({shade, angle});
    long double work =
        0;  // the search's lines are at most n pixels long, per form and target: counted before any search
    for (const long long n : request.pixels)
        work += static_cast<long double>(n) * static_cast<long double>(request.forms.size()) *
                static_cast<long double>(request.targets.size());
    if (work > max_widths_work)
        throw InputError("--pixels: the query has " + std::to_string(static_cast<long long>(work)) +
                         " pixels (the sum of n, times " + std::to_string(request.forms.size()) + " forms and " +
                         std::to_string(request.targets.size()) + " targets), more than " +
                         std::to_string(max_widths_work) + ": narrow --pixels, --forms or the targets");
    request.objective = explore::parse_objective(r.objective);
    request.min_pixels = r.min_pixels;
    request.setup_error_lsb = r.setup_error_lsb;
    request.psi_min_deg = r.psi_min_deg;
    request.psi_max_deg = r.psi_max_deg;
    request.threads = r.threads;
    request.seed = static_cast<std::uint64_t>(r.seed);
    request.progress = !r.no_progress;
    request.command_line = command_line;
    request.csv_on_stdout = r.csv == "-";
    if (!r.csv.empty() && !request.csv_on_stdout) request.csv = NamedFile{r.csv, "--csv"};
    return request;
}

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

// One updating line on a terminal (a line per step otherwise): the step and the time left, by the
// pixels done so far (the work of a step grows with n).
class Progress {
public:
    Progress(bool on, double total_work) : on_(on), tty_(on && isatty(STDERR_FILENO)), total_(total_work) {}
    void step(const std::string& what, double work) {
        if (!on_) return;
        std::string eta;
        if (done_ > 0) {
            const double seconds = elapsed() * (total_ - done_) / done_;
            eta = ", about " + std::to_string(static_cast<long long>(seconds + 0.5)) + " s left";
        }
        std::fprintf(stderr, tty_ ? "\r\033[Knormgen widths: %s%s" : "normgen widths: %s%s\n", what.c_str(),
                     eta.c_str());
        done_ += work;
    }
    void finish() {
        if (on_ && tty_) std::fprintf(stderr, "\r\033[K");
    }

private:
    double elapsed() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
    bool on_, tty_;
    double total_, done_ = 0;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};
}  // namespace

void widths_session(const WidthsRequest& request, std::ostream& standard_output) {
    output::announce_written_files(request.progress);  // --no-progress: no "wrote FILE" lines either
    output::OutputSet outputs;
    output::AtomicFile* csv = request.csv ? &outputs.add(request.csv->path, request.csv->name) : nullptr;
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
    std::ostream* csv_out = request.csv_on_stdout ? &standard_output : csv ? &csv->stream() : nullptr;
    if (csv_out) explore::write_widths_header(*csv_out, keys);

    explore::WidthsTable table;
    table.domain = {request.min_pixels, 0, {request.psi_min_deg, request.psi_max_deg}, request.setup_error_lsb};
    table.objective = request.objective;
    double total_work = 0;
    for (const long long n : request.pixels)
        total_work += static_cast<double>(n) * static_cast<double>(request.forms.size());
    Progress progress(request.progress, total_work);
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
    explore::WidthsSteps steps;
    steps.begin = [&](const explore::Form& form, long long n) {
        progress.step(form.name() + " n=" + std::to_string(n), static_cast<double>(n));
    };
    steps.row = [&](const explore::WidthsRow& row) {
        if (csv_out) explore::write_widths_row(*csv_out, row);
        table.rows.push_back(row);
    };
    steps.end = [&] {
        if (csv_out) csv_out->flush();
    };
    explore::widths_rows(query, steps);
    progress.finish();
    if (!request.csv_on_stdout) {
        explore::write_widths_table(standard_output, table);
        standard_output.flush();
    }
    if (csv) outputs.commit();
}

}  // namespace normgen::tb
