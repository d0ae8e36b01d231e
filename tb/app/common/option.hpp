#pragma once
// Every option of every command, declared once: its name, its value's name, what it sets, its
// default and range (the code's constants), and the field it fills. The help line is rendered from
// the declaration, the range is checked by it, and a FieldError naming its field is told as the
// option, because the declaration knows both (cli::Command, app/common/command_line.hpp, puts
// declarations on a command).
#include <optional>
#include <string>

#include "app/common/field_text.hpp"

namespace normgen::cli {

// The field an option fills as the model names it: its own name in snake case ("--cos-width":
// "cos_width") unless the declaration names another ("--ff-set": "flip_flop_set").
std::string field_of(const std::string& name, const std::string& declared_field);

struct FlagOption {
    std::string name;  // "--quiet"
    std::string help;
};

// A text the request parses (a file, a list, a vector, one of a few names).
struct TextOption {
    std::string name;  // "--na"
    std::string value_name;  // "X,Y,Z"
    std::string help;  // "normal at the first pixel"
    // Shown as "(default 0,0,1)"; none: no default, or the help says it.
    std::optional<std::string> fallback = std::nullopt;
    std::string field = "";

    std::string help_text() const;
    std::string read(const std::optional<std::string>& given) const;  // given, else the default
};

// Where an integer's range is checked: as the command line is parsed, or by the request, whose
// bound the other options set (--pixels by the counter's width), in a message saying so.
enum class Checked { when_parsed, by_request };

struct IntegerOption {
    std::string name;  // "--width"
    std::string value_name;  // "W", or the values: "0|1"
    std::string help;  // "normal registers and adders, bits"
    long long min, max;  // the widest range
    std::optional<long long> fallback;
    std::string field = "";
    std::string fallback_text = "";  // a default that is no number: "all cores"
    Checked checked = Checked::when_parsed;

    std::string range_text() const;  // "6..48", "0..2^62"; none for a value name listing the values
    std::string help_text() const;  // "normal registers and adders, bits, 6..48 (default 24)"
    long long read(const std::optional<long long>& given) const;
    // A bound the other options set: [min, max_here], told with where it comes from ("the line has 14
    // strobes"); `fallback_here` stands for the declared default where that depends on them too.
    long long read(const std::optional<long long>& given, long long max_here, const std::string& why) const;
    long long read(const std::optional<long long>& given, long long min_here, long long max_here,
                   long long fallback_here, const std::string& why) const;
};

struct NumberOption {
    std::string name;  // "--target-shade8"
    std::string value_name;
    std::string help;
    double min, max;
    tb::Lower lower;  // (min, max] or [min, max]
    std::optional<double> fallback;
    std::string field = "";

    std::string range_text() const;  // "(0, 255]"
    std::string help_text() const;  // "..., (0, 255] (default 0.5)"
    double read(const std::optional<double>& given) const;
};

}  // namespace normgen::cli
