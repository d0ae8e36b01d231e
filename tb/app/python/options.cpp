#include "app/python/options.hpp"

#include <regex>

#include "output/one_line.hpp"

namespace py = pybind11;

namespace normgen::python {

cli::Args command_line_of(const py::dict& given) {
    cli::Args args;
    for (const auto& [key, value] : given) {
        const std::string name = py::cast<std::string>(key);
        // --name=value: a value may start with "--" (a file of that name).
        if (!py::isinstance<py::bool_>(value)) args.push_back(name + "=" + py::cast<std::string>(value));
        else if (py::cast<bool>(value)) args.push_back(name);
    }
    return args;
}

std::string keyword_message(const InputError& error) {
    const std::string text = error.what();
    // Every option as its keyword: --cos-width -> cos_width.
    std::string out;
    const std::regex option("(^|[^A-Za-z0-9_-])--([a-z][a-z0-9-]*)");
    auto last = text.cbegin();
    for (std::sregex_iterator it(text.begin(), text.end(), option), end; it != end; ++it) {
        out.append(last, (*it)[0].first);
        out += (*it)[1].str();
        std::string keyword = (*it)[2].str();
        for (char& c : keyword)
            if (c == '-') c = '_';
        out += keyword;
        last = (*it)[0].second;
    }
    out.append(last, text.cend());
    return output::one_line(out);
}

void check_interrupt() {
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
}

}  // namespace normgen::python
