#include "app/widths/session.hpp"

#include <chrono>
#include <cstdio>
#include <unistd.h>

#include "output/output_set.hpp"
#include <normgen/explore/widths_table.hpp>

namespace normgen::tb {

namespace {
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
    const explore::HeaderKeys keys = widths_header(request);
    std::ostream* csv_out = request.csv_on_stdout ? &standard_output : csv ? &csv->stream() : nullptr;
    if (csv_out) explore::write_widths_header(*csv_out, keys);

    explore::WidthsTable table;
    table.domain = {request.min_pixels, 0, {request.psi_min_deg, request.psi_max_deg}, request.setup_error_lsb};
    table.objective = request.objective;
    double total_work = 0;
    for (const long long n : request.pixels)
        total_work += static_cast<double>(n) * static_cast<double>(request.forms.size());
    Progress progress(request.progress, total_work);
    const explore::WidthsQuery query = widths_query(request);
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
