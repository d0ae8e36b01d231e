// The compiled part of the Python package normgen (docs/python.md): the model layer, no SystemC.
// normgen/__init__.py gives the public functions their keywords, defaults and DataFrames.
#include <pybind11/pybind11.h>

#include <string>

#include <normgen/explore/form_registry.hpp>
#include "app/python/options.hpp"

namespace py = pybind11;

namespace normgen::python {
void bind_reference(py::module_& m);
void bind_sweep(py::module_& m);
void bind_widths(py::module_& m);
void bind_render(py::module_& m);
}  // namespace normgen::python

PYBIND11_MODULE(_normgen, m) {
    using namespace normgen;
    m.doc() = "normgen's model layer (reference arithmetic, exploration, renderer); use the package normgen.";
    // Bad input: the CLI's one-line text with its options as keywords.
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const InputError& e) {
            py::set_error(PyExc_ValueError, python::keyword_message(e).c_str());
        }
    });
    python::bind_reference(m);
    python::bind_sweep(m);
    python::bind_widths(m);
    python::bind_render(m);
    m.attr("__version__") = NORMGEN_VERSION;
    m.attr("default_widths_forms") = explore::default_widths_forms;
    py::list forms;  // every form of the table in its order, a parameterised one with its documented example
    for (const explore::FormEntry& e : explore::form_table())
        forms.append(e.parameter ? std::string(e.name) + ":" + e.example : std::string(e.name));
    m.attr("forms") = forms;
}
