#pragma once
// What the Python functions hand to C++: a command's options as the CLI takes them, parsed by the
// command's own declarations (cli::Command), so every check and error is the CLI's; and that
// error as Python tells it, each option as its keyword (--cos-width -> cos_width).
#include <string>

#include <pybind11/pybind11.h>

#include <normgen/ref/input_error.hpp>
#include "app/common/commands.hpp"

namespace normgen::python {

// `given` {"--width": "20", "--no-progress": True, "--quiet": False} as the command line
// ["--width=20", "--no-progress"].
cli::Args command_line_of(const pybind11::dict& given);

// The CLI's message of `error` (cli::Command::telling has told its fields as options), each --option as its keyword.
std::string keyword_message(const InputError& error);

// Raises KeyboardInterrupt (through pybind11::error_already_set) if Ctrl-C came; takes the GIL.
void check_interrupt();

}  // namespace normgen::python
