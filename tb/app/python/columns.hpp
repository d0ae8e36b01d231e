#pragma once
// Columns handed to Python as NumPy arrays (copied once, owned by the array).
#include <string>
#include <utility>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

namespace normgen::python {

template <typename T>
pybind11::array_t<T> to_array(const std::vector<T>& values) {
    return pybind11::array_t<T>(static_cast<pybind11::ssize_t>(values.size()), values.data());
}

// `# key=value` lines of a CSV header, in order, as a dict (the rest of the text ignored).
pybind11::dict header_keys(const std::string& csv_text);

}  // namespace normgen::python
