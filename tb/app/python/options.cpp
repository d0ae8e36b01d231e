#include "app/python/options.hpp"

#include <regex>

#include "app/common/error_line.hpp"
#include "output/one_line.hpp"

namespace py = pybind11;

namespace normgen::python {

OptionMap::OptionMap(std::initializer_list<const char*> declared, const py::dict& given) {
    for (const char* name : declared) {
        values_[name] = std::nullopt;
        flags_[name] = false;
    }
    for (const auto& [key, value] : given) {
        const std::string name = py::cast<std::string>(key);
        if (!values_.count(name)) throw std::logic_error("normgen: option " + name + " is not one of the command's");
        if (py::isinstance<py::bool_>(value)) flags_[name] = py::cast<bool>(value);
        else values_[name] = py::cast<std::string>(value);
    }
}

std::string keyword_message(const InputError& error) {
    const std::string text = cli::option_message(error);  // the CLI's text, fields told as options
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
