// normgen.widths: `normgen widths`' options read by the command's own declarations and request
// (tb/app/widths/request.cpp), the rows of explore::widths_rows with the GIL released (Ctrl-C seen
// before each form and n), the CSV text its writer makes.
#include <sstream>

#include <pybind11/functional.h>
#include <pybind11/pybind11.h>

#include "app/python/options.hpp"
#include "app/widths/request.hpp"
#include <normgen/explore/widths_csv.hpp>

namespace py = pybind11;

namespace normgen::python {

namespace {
using StepHook = std::function<void(const std::string& form, long long pixels)>;

std::string widths_of(const tb::WidthsOptions& o, const std::string& command, const StepHook& progress) {
    const tb::WidthsRequest request = tb::widths_request(o, command);
    const explore::WidthsQuery query = tb::widths_query(request);
    const explore::HeaderKeys keys = tb::widths_header(request);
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

std::string widths(const py::dict& given, const std::string& command, const StepHook& progress) {
    tb::WidthsOptions o;
    cli::Command c("normgen widths", "");
    cli::add_widths_query_options(c, o);
    c.parse(command_line_of(given));
    return c.telling([&] { return widths_of(o, command, progress); });
}
}  // namespace

void bind_widths(py::module_& m) {
    m.def("_widths", &widths, py::arg("options"), py::arg("command"), py::arg("progress") = StepHook(),
          "`normgen widths --csv -` as text.");
}

}  // namespace normgen::python
