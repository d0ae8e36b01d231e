#pragma once
// The command line on CLI11: CLI11 holds every option, prints the help and parses, every command
// through cli::parse. Each command puts its options' declarations on a Command, which binds them to
// typed slots checked by number_in / integer_in, with the contract messages of app/common/field_text.hpp.
#include <functional>
#include <map>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "app/common/commands.hpp"
#include "app/common/option.hpp"
#include <normgen/ref/input_error.hpp>

namespace normgen::cli {

// The one parser path of every command: names unknown options, a value given to a flag
// (`--no-progress=1`), missing values and options given twice, then parses `args` into `app`.
// Returns 0 after --help (printed on standard output, checked), nullopt when the command should
// go on; every error is an InputError.
std::optional<int> parse(CLI::App& app, const Args& args);

// Checks for typed CLI11 options, with the messages of tb::parse_number / tb::parse_integer:
// finite (NaN passes CLI::Range), in range, the range printed as it is enforced. Transforms (use
// ->transform): the text CLI11 converts is the value checked, in decimal (CLI11 alone would read
// "010" as octal 8).
CLI::Validator number_in(const std::string& name, double min, double max, tb::Lower lower = tb::Lower::closed);
CLI::Validator integer_in(const std::string& name, long long min, long long max);
// Only that it is an integer, for a range the request checks (Checked::by_request).
CLI::Validator integer_text(const std::string& name);

// Every command's help in one style: "Usage: normgen X [OPTIONS]", "--help  this help", each
// option as "--name VALUE  what it does (default D) (required)", without CLI11's types and ranges
// (the description gives the range). Each VALUE is the declaration's value name (->option_text()).
void curate_help(CLI::App& app, const std::string& program);

// "normgen sweep --widths 8..10": the command as given, for a CSV header.
std::string command_text(const std::string& program, const Args& args);

// A command's options on CLI11, each from its declaration (app/common/option.hpp), bound to a typed
// slot of the command's options struct and checked by its range as the command line is parsed.
// A FieldError from the command's work is told as the option declared to fill that field.
class Command {
public:
    Command(const std::string& program, const std::string& description);  // program: "normgen run"

    void group(const std::string& name) { group_ = name; }  // the help's group of the options added next
    CLI::Option* add(const FlagOption& option, bool& slot);
    CLI::Option* add(const TextOption& option, std::optional<std::string>& slot);
    CLI::Option* add(const IntegerOption& option, std::optional<long long>& slot);
    CLI::Option* add(const NumberOption& option, std::optional<double>& slot);

    std::optional<int> parse(const Args& args) { return cli::parse(app_, args); }
    // Parses `args` and runs `body`, whose FieldErrors are told (0 after --help).
    int run(const Args& args, const std::function<int()>& body);
    // `error`'s message, each field of a FieldError (its first appearance as a whole word) told as its option.
    std::string told(const InputError& error) const;
    // Runs `body`, rethrowing a FieldError as the InputError of told().
    template <typename Body>
    auto telling(Body&& body) const -> decltype(body()) {
        try {
            return body();
        } catch (const FieldError& e) {
            throw InputError(told(e));
        }
    }

private:
    CLI::Option* declare(CLI::Option* option, const std::string& name, const std::string& field);

    CLI::App app_;
    std::string group_ = "Options";
    std::map<std::string, std::string> option_of_field_;
};

}  // namespace normgen::cli
