#pragma once
// Every error is one line `normgen COMMAND: error: ...`: a control character in a value the user
// gave (a newline in a file name) is shown escaped, so it cannot split or forge a message; a
// model's FieldError is told in the options that set its fields.
#include <string>

#include <normgen/ref/input_error.hpp>
#include "output/one_line.hpp"

namespace normgen::cli {

using output::one_line;

// The option that sets a model field: --ff-set for flip_flop_set, --cos-width for cos_width.
std::string option_of(const std::string& field);
// The message with each field of a FieldError (its first appearance as a whole word) told as its option.
std::string option_message(const InputError& error);

}  // namespace normgen::cli
