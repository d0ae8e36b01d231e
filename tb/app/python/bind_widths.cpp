// normgen.widths: `normgen widths`' options checked as its session checks them
// (tb/app/widths/session.cpp, command.cpp), the rows of explore::widths_rows with the
// GIL released (Ctrl-C seen before each form and n), the CSV text its writer makes.
#include <sstream>

#include <pybind11/functional.h>
#include <pybind11/pybind11.h>

#include "app/python/options.hpp"
#include "app/common/threads.hpp"
#include <normgen/explore/form_registry.hpp>
#include <normgen/explore/list_parse.hpp>
#include <normgen/explore/widths_query.hpp>
#include "app/common/field_text.hpp"

namespace py = pybind11;

namespace normgen::python {

namespace {
std::string list_text(const std::vector<explore::WidthTarget>& targets, bool degrees) {
    std::string text;
    for (const auto& t : targets) {
        const std::string item = degrees ? (t.degrees ? tb::real_text(*t.degrees) : "") : tb::real_text(t.shade8);
        if (item.empty() || text.find(item) != std::string::npos) continue;
        text += (text.empty() ? "" : ",") + item;
    }
    return text;
}

using StepHook = std::function<void(const std::string& form, long long pixels)>;

std::string widths(const py::dict& given, const std::string& command, const StepHook& progress) {
    const OptionMap o({"--pixels", "--target-shade8", "--target-deg", "--min-pixels", "--setup-error-lsb", "--forms",
                       "--psi-min-deg", "--psi-max-deg", "--threads", "--seed", "--objective"},
                      given);
    if (!o.has("--pixels")) throw InputError("--pixels is required");
    // In the order CLI11 checks the typed options, then widths_request's checks.
    const long long min_pixels = o.integer("--min-pixels", 3, 3, explore::max_widths_pixels);
    const double setup_error_lsb = o.real("--setup-error-lsb", 0.5, 0.5, 4.0, tb::Lower::closed);
    const double psi_min = o.real("--psi-min-deg", 0, 0, explore::max_psi_deg, tb::Lower::closed);
    const double psi_max = o.real("--psi-max-deg", explore::max_psi_deg, 0, explore::max_psi_deg, tb::Lower::closed);
    const int threads = static_cast<int>(o.integer("--threads", tb::all_cores(), 1, 256));
    const long long seed = o.integer("--seed", 1, 0, 1LL << 62);
    if (psi_min > psi_max) throw InputError("--psi-min-deg must not exceed --psi-max-deg");
    explore::WidthsQuery query;
    query.pixels = explore::parse_int_list(*o.value("--pixels"), "--pixels", 3, explore::max_widths_pixels);
    for (const long long n : query.pixels)
        if (min_pixels > n)
            throw InputError("--min-pixels " + std::to_string(min_pixels) + " exceeds --pixels " + std::to_string(n));
    const auto forms = explore::parse_forms(o.text("--forms", explore::default_widths_forms));
    for (const auto& form : forms) query.forms.push_back(form.get());
    const std::vector<double> shades =
        explore::parse_real_list(o.text("--target-shade8", "0.5"), "--target-shade8", 1e-9, 255);
    std::vector<std::optional<double>> angles{std::nullopt};
    if (auto text = o.value("--target-deg")) {
        angles.clear();
        for (const double a : explore::parse_real_list(*text, "--target-deg", 1e-12, 180)) angles.emplace_back(a);
    }
    for (const double shade : shades)
        for (const auto& angle : angles) query.targets.push_back({shade, angle});
    long double work = 0;
    for (const long long n : query.pixels)
        work += static_cast<long double>(n) * static_cast<long double>(forms.size()) *
                static_cast<long double>(query.targets.size());
    if (work > explore::max_widths_work)
        throw InputError("--pixels: the query has " + std::to_string(static_cast<long long>(work)) +
                         " pixels (the sum of n, times " + std::to_string(forms.size()) + " forms and " +
                         std::to_string(query.targets.size()) + " targets), more than " +
                         std::to_string(explore::max_widths_work) + ": narrow --pixels, --forms or the targets");
    query.min_pixels = min_pixels;
    query.psi = {psi_min, psi_max};
    query.setup_error_lsb = setup_error_lsb;
    query.threads = threads;
    query.seed = static_cast<std::uint64_t>(seed);
    query.objective = explore::parse_objective(o.text("--objective", "area"));

    // The header of tb::widths_session.
    std::string ranges;
    for (const long long n : query.pixels)
        ranges += (ranges.empty() ? "" : ",") + std::to_string(min_pixels) + ".." + std::to_string(n);
    explore::HeaderKeys keys = {
        {"command", command},
        {"target_shade8_lsb", list_text(query.targets, false)},
        {"psi_range_deg", tb::real_text(psi_min) + ".." + tb::real_text(psi_max)},
        {"pixels_range", ranges},
        {"setup_error_lsb", tb::real_text(setup_error_lsb)},
        {"shade8_lsb", "255*|N-ideal| (worst case of N.L over unit L)"},
        {"certified",
         "bound_shade8_lsb is proven for every line of pixels_range and psi_range_deg (docs/error-bound.md)"},
        {"unbroken", "no line the adversarial search tried exceeds the target: evidence, not proof"}};
    if (query.targets.front().degrees) keys.emplace_back("target_deg", list_text(query.targets, true));
    if (query.objective != explore::Objective::area)
        keys.emplace_back("objective", explore::to_string(query.objective));
    std::ostringstream csv;
    explore::write_widths_header(csv, keys);
    explore::WidthsSteps steps;
    steps.begin = [&progress](const explore::Form& form, long long n) {
        check_interrupt();
        if (progress) {
            py::gil_scoped_acquire gil;
            progress(form.name(), n);
        }
    };
    steps.row = [&csv](const explore::WidthsRow& row) { explore::write_widths_row(csv, row); };
    {
        py::gil_scoped_release unlocked;
        explore::widths_rows(query, steps);
    }
    return csv.str();
}
}  // namespace

void bind_widths(py::module_& m) {
    m.def("_widths", &widths, py::arg("options"), py::arg("command"), py::arg("progress") = StepHook(),
          "`normgen widths --csv -` as text.");
}

}  // namespace normgen::python
