#pragma once
// An integer option declared once: its name, its value's name, what it sets, its range and its
// default, all from the code's constants. The help line is rendered from it and the range checked
// by it, so the help cannot drift from the check and every error names the option.
#include <string>

#include "app/common/option_values.hpp"

namespace normgen::tb {

struct IntegerOption {
    const char* name;        // "--width"
    const char* value_name;  // "W"
    const char* help;        // what it sets: "normal registers and adders, bits"
    long long min, max, fallback;

    // "normal registers and adders, bits, 6..48 (default 24)"
    std::string help_text() const;
    // The value given (checked against the range), else the default.
    long long read(const OptionValues& values) const;
};

}  // namespace normgen::tb
