#pragma once
// Every error is one line `normgen COMMAND: error: ...`: a control character in a value the user
// gave (a newline in a file name) is shown escaped, so it cannot split or forge a message; a
// model's FieldError is told in the options that set its fields.
#include <cstdio>
#include <string>

#include "input_error.hpp"

namespace normgen::cli {

inline std::string one_line(const std::string& text) {
    std::string out;
    for (const char c : text) {
        const auto u = static_cast<unsigned char>(c);
        if (c == '\n') out += "\\n";
        else if (c == '\r') out += "\\r";
        else if (c == '\t') out += "\\t";
        else if (u < 0x20 || u == 0x7f) {
            char hex[5];
            std::snprintf(hex, sizeof hex, "\\x%02x", u);
            out += hex;
        } else out += c;
    }
    return out;
}

// The option that sets a model field: --ff-set for flip_flop_set, --cos-width for cos_width.
std::string option_of(const std::string& field);
// The message with each field of a FieldError (its first appearance as a whole word) told as its option.
std::string option_message(const InputError& error);

}  // namespace normgen::cli
