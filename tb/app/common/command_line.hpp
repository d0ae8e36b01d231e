#pragma once
// The command line on CLI11: CLI11 holds every option, prints the help and parses, every command
// through cli::parse. Commands with typed options (widths, render) bind them to a request, checked
// by number_in / integer_in; the others take their values as text in a CommandLine, typed by
// tb::OptionValues; both give the same contract messages (app/common/field_text.hpp).
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "app/common/commands.hpp"
#include "app/common/option_values.hpp"

namespace normgen::cli {

// The one parser path of every command: names unknown options, a value given to a flag
// (`--no-progress=1`), missing values and options given twice, then parses `args` into `app`.
// Returns 0 after --help (printed on standard output, checked), nullopt when the command should
// go on; every error is an InputError.
std::optional<int> parse(CLI::App& app, const Args& args);

// Checks for typed CLI11 options, with the messages of tb::parse_number / tb::parse_integer:
// finite (NaN passes CLI::Range), in range, the range printed as it is enforced.
CLI::Validator number_in(const std::string& name, double min, double max, tb::Lower lower = tb::Lower::closed);
CLI::Validator integer_in(const std::string& name, long long min, long long max);

// Every command's help in one style: "Usage: normgen X [OPTIONS]", "--help  this help", each
// option as "--name VALUE  what it does (default D) (required)", without CLI11's types and ranges
// (the description gives the range). The typed commands set each VALUE with ->option_text().
void curate_help(CLI::App& app, const std::string& program);

// "normgen sweep --widths 8..10": the command as given, for a CSV header.
std::string command_text(const std::string& program, const Args& args);

class CommandLine : public tb::OptionValues {
public:
    CommandLine(const std::string& program, const std::string& description);  // program: "normgen run"

    // `--name VALUE`; the help shows "--name VALUE  help" in `group`.
    void value(const std::string& name, const std::string& value_name, const std::string& help,
               const std::string& group = "Options");
    void flag(const std::string& name, const std::string& help, const std::string& group = "Options");

    std::optional<int> parse(const Args& args) { return cli::parse(app_, args); }

    using tb::OptionValues::flag;
    using tb::OptionValues::value;

private:
    CLI::App app_;
};

}  // namespace normgen::cli
