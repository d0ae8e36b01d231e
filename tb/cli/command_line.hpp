#pragma once
// One command's options on CLI11: CLI11 holds the definitions and prints the help; the values
// arrive as text and are typed here, so every error is the one-line contract of
// docs/robustness.md ("--width must be an integer in [6, 48], got 5"), naming the option.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "commands.hpp"

namespace normgen::cli {

class CommandLine {
public:
    CommandLine(const std::string& program, const std::string& description);  // program: "normgen run"

    // `--name VALUE`; the help shows "--name VALUE  help" in `group`.
    void value(const std::string& name, const std::string& value_name, const std::string& help,
               const std::string& group = "Options");
    void flag(const std::string& name, const std::string& help, const std::string& group = "Options");

    // Parses `args`. Returns an exit code when the command is over (0 after --help), nullopt to go
    // on. Unknown options, missing values and options given twice are InputErrors.
    std::optional<int> parse(const Args& args);

    bool has(const std::string& name) const { return values_.at(name).has_value(); }
    bool flag(const std::string& name) const { return flags_.at(name); }
    const std::optional<std::string>& value(const std::string& name) const { return values_.at(name); }
    std::string text(const std::string& name, const std::string& fallback) const;
    // `why`, if given, follows the message in parentheses: where a bound comes from.
    long long integer(const std::string& name, long long fallback, long long min, long long max,
                      const std::string& why = "") const;
    // A finite number in (min, max], or [min, max] with Lower::closed.
    enum class Lower { open, closed };
    double real(const std::string& name, double fallback, double min, double max, Lower lower = Lower::open) const;

private:
    CLI::App app_;
    std::map<std::string, std::optional<std::string>> values_;
    std::map<std::string, bool> flags_;
};

}  // namespace normgen::cli
