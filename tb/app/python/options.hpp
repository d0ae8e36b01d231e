#pragma once
// What the Python functions hand to C++: a command's options as the CLI would receive them (name ->
// text, flags), so the CLI's own parsers read them and every error is the CLI's one-line text; and
// that text as Python tells it, each option as its keyword (--cos-width -> cos_width).
#include <initializer_list>
#include <string>

#include <pybind11/pybind11.h>

#include <normgen/ref/input_error.hpp>
#include "app/common/option_values.hpp"

namespace normgen::python {

class OptionMap : public tb::OptionValues {
public:
    // `declared`: every option the command's parsers may ask for; `given`: {"--width": "20", "--no-progress": True}.
    OptionMap(std::initializer_list<const char*> declared, const pybind11::dict& given);
};

// The CLI's message of `error` (fields told as options, as tb/app tells them), each --option as its keyword.
std::string keyword_message(const InputError& error);

// Raises KeyboardInterrupt (through pybind11::error_already_set) if Ctrl-C came; takes the GIL.
void check_interrupt();

}  // namespace normgen::python
