#include "widths_session.hpp"

#include <cstdio>

#include "field_text.hpp"
#include "form_registry.hpp"
#include "input_error.hpp"
#include "list_parse.hpp"
#include "output_set.hpp"
#include "widths_csv.hpp"

namespace normgen::tb {

WidthsJob widths_job(const WidthsRequest& r, const std::string& command_line) {
    if (r.psi_min_deg > r.psi_max_deg) throw InputError("--psi-min-deg must not exceed --psi-max-deg");
    WidthsJob job;
    job.pixels = explore::parse_int_list(r.pixels, "--pixels", 3, max_widths_pixels);
    job.forms = explore::parse_forms(r.forms);
    long double work = 0;  // the search's lines are n pixels long, per form: counted before any search
    for (const long long n : job.pixels) work += static_cast<long double>(n) * static_cast<long double>(job.forms.size());
    if (work > max_widths_work)
        throw InputError("--pixels: the query has " + std::to_string(static_cast<long long>(work)) +
                         " pixels over all forms (the sum of n times " + std::to_string(job.forms.size()) +
                         " forms), more than " + std::to_string(max_widths_work) + ": narrow --pixels or --forms");
    job.target.shade8 = r.target_shade8;
    job.target.degrees = r.target_deg;
    job.psi_min_deg = r.psi_min_deg;
    job.psi_max_deg = r.psi_max_deg;
    job.threads = r.threads;
    job.seed = static_cast<std::uint64_t>(r.seed);
    job.progress = !r.no_progress;
    job.command_line = command_line;
    if (!r.csv.empty()) job.csv = NamedFile{r.csv, "--csv"};
    return job;
}

void widths_session(const WidthsJob& job, std::ostream& standard_output) {
    output::announce_written_files(job.progress);  // --no-progress: no "wrote FILE" lines either
    output::OutputSet outputs;
    output::AtomicFile* csv = job.csv ? &outputs.add(job.csv->path, job.csv->name) : nullptr;
    const explore::WidthTarget& target = job.target;
    explore::HeaderKeys keys = {{"command", job.command_line},
                                {"target_shade8_lsb", real_text(target.shade8)},
                                {"psi_range_deg", real_text(job.psi_min_deg) + ".." + real_text(job.psi_max_deg)},
                                {"shade8_lsb", "255*|N-ideal| (worst case of N.L over unit L)"},
                                {"certified", "bound_shade8_lsb is proven for every line in psi_range_deg (docs/error-bound.md)"},
                                {"unbroken", "no line the adversarial search tried exceeds the target: evidence, not proof"}};
    if (target.degrees) keys.emplace_back("target_deg", real_text(*target.degrees));
    std::ostream& out = csv ? csv->stream() : standard_output;
    explore::write_widths_header(out, keys);
    for (const auto& form : job.forms)
        for (const long long n : job.pixels) {
            explore::WidthQuery q;
            q.form = form.get();
            q.pixels = n;
            q.target = target;
            q.psi = {job.psi_min_deg, job.psi_max_deg};
            q.search.threads = job.threads;
            q.search.seed = job.seed;
            if (job.progress) q.progress = [](const std::string& m) { std::fprintf(stderr, "normgen widths: %s\n", m.c_str()); };
            for (const explore::WidthAnswer& a : explore::choose_widths(q))
                explore::write_widths_row(out, {form->name(), n, target, form.get(), a});
            out.flush();
        }
    if (csv) outputs.commit();
}

}  // namespace normgen::tb
