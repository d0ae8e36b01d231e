#pragma once
// The command line on CLI11: CLI11 holds every option, prints the help and parses. Commands with
// typed options (widths, render) bind them to a request with CLI11 checking the ranges; the others
// take their values as text in a CommandLine, typed by tb::OptionValues into the contract messages.
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "option_values.hpp"

namespace normgen::cli {

// Parses `args` into `app`. Returns 0 after --help (printed on standard output, checked), nullopt
// when the command should go on; a parse error is an InputError.
std::optional<int> parse(CLI::App& app, const Args& args);

// "normgen sweep --widths 8..10": the command as given, for a CSV header.
std::string command_text(const std::string& program, const Args& args);

class CommandLine : public tb::OptionValues {
public:
    CommandLine(const std::string& program, const std::string& description);  // program: "normgen run"

    // `--name VALUE`; the help shows "--name VALUE  help" in `group`.
    void value(const std::string& name, const std::string& value_name, const std::string& help,
               const std::string& group = "Options");
    void flag(const std::string& name, const std::string& help, const std::string& group = "Options");

    // cli::parse after naming unknown options, missing values and options given twice (InputErrors).
    std::optional<int> parse(const Args& args);

    using tb::OptionValues::flag;
    using tb::OptionValues::value;

private:
    CLI::App app_;
};

}  // namespace normgen::cli
