#include "app/python/columns.hpp"

#include <sstream>

namespace py = pybind11;

namespace normgen::python {

py::dict header_keys(const std::string& csv_text) {
    py::dict keys;
    std::istringstream in(csv_text);
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("# ", 0) != 0) continue;
        const std::size_t equals = line.find('=');
        if (equals == std::string::npos) continue;
        keys[py::str(line.substr(2, equals - 2))] = py::str(line.substr(equals + 1));
    }
    return keys;
}

}  // namespace normgen::python
