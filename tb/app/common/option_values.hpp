#pragma once
// A command's options as the user gave them (name -> text), typed here so every error is the
// one-line contract of docs/robustness.md ("--width must be an integer in [6, 48], got 5"),
// naming the option. app/common/command_line's CommandLine declares the options and fills these values.
#include <map>
#include <optional>
#include <string>

#include "app/common/field_text.hpp"

namespace normgen::tb {

class OptionValues {
public:
    bool has(const std::string& name) const { return values_.at(name).has_value(); }
    bool flag(const std::string& name) const { return flags_.at(name); }
    const std::optional<std::string>& value(const std::string& name) const { return values_.at(name); }
    std::string text(const std::string& name, const std::string& fallback) const;
    // `why`, if given, follows the message in parentheses: where a bound comes from.
    long long integer(const std::string& name, long long fallback, long long min, long long max,
                      const std::string& why = "") const;
    // A finite number in (min, max], or [min, max] with Lower::closed (tb::parse_number).
    using Lower = tb::Lower;
    double real(const std::string& name, double fallback, double min, double max, Lower lower = Lower::open) const;

protected:
    std::map<std::string, std::optional<std::string>> values_;
    std::map<std::string, bool> flags_;
};

}  // namespace normgen::tb
