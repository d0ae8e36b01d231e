#pragma once
// One command's options on CLI11: CLI11 holds the definitions and prints the help; the values
// arrive as text, typed by tb::OptionValues.
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "option_values.hpp"

namespace normgen::cli {

class CommandLine : public tb::OptionValues {
public:
    CommandLine(const std::string& program, const std::string& description);  // program: "normgen run"

    // `--name VALUE`; the help shows "--name VALUE  help" in `group`.
    void value(const std::string& name, const std::string& value_name, const std::string& help,
               const std::string& group = "Options");
    void flag(const std::string& name, const std::string& help, const std::string& group = "Options");

    // Parses `args`. Returns an exit code when the command is over (0 after --help), nullopt to go
    // on. Unknown options, missing values and options given twice are InputErrors.
    std::optional<int> parse(const Args& args);

    using tb::OptionValues::flag;
    using tb::OptionValues::value;

private:
    CLI::App app_;
};

}  // namespace normgen::cli
