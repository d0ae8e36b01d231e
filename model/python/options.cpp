#include "options.hpp"

#include <map>
#include <regex>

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

namespace {
// tb/cli's option_of: the option that sets a model field.
std::string option_of(const std::string& field) {
    static const std::map<std::string, std::string> renamed = {{"flip_flop_set", "--ff-set"}, {"ff41_data", "--ff41-d"}};
    if (const auto it = renamed.find(field); it != renamed.end()) return it->second;
    std::string option = "--" + field;
    for (char& c : option)
        if (c == '_') c = '-';
    return option;
}
}  // namespace

std::string keyword_message(const InputError& error) {
    std::string text = error.what();
    if (const auto* fields = dynamic_cast<const FieldError*>(&error))
        for (const std::string& field : fields->fields()) {
            // As tb/cli: its first appearance as a whole word only; a value quoted later stays as given.
            const std::regex whole("(^|[^A-Za-z0-9_-])" + field + "(?![A-Za-z0-9_-])");
            text = std::regex_replace(text, whole, "$1" + option_of(field), std::regex_constants::format_first_only);
        }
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
