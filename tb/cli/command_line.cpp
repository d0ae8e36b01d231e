#include "command_line.hpp"

#include <iostream>

#include "input_error.hpp"
#include "standard_output.hpp"

namespace normgen::cli {

std::optional<int> parse(CLI::App& app, const Args& args) {
    std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them last first
    try {
        app.parse(reversed);
    } catch (const CLI::CallForHelp&) {
        std::cout << app.help();
        output::finish_standard_output();
        return 0;
    } catch (const CLI::ParseError& e) {
        std::string message = e.what();  // a line break in a quoted value reads as a space, as it did
        for (char& c : message)
            if (c == '\n' || c == '\r') c = ' ';
        throw InputError(message);
    }
    return std::nullopt;
}

std::string command_text(const std::string& program, const Args& args) {
    std::string line = program;
    for (const auto& a : args) line += " " + a;
    return line;
}

CommandLine::CommandLine(const std::string& program, const std::string& description)
    : app_(description, program) {
    app_.set_help_flag("--help", "this help");
}

void CommandLine::value(const std::string& name, const std::string& value_name, const std::string& help,
                        const std::string& group) {
    app_.add_option(name, values_[name], help)->type_name(value_name)->group(group);
}

void CommandLine::flag(const std::string& name, const std::string& help, const std::string& group) {
    app_.add_flag(name, flags_[name], help)->group(group);
}

std::optional<int> CommandLine::parse(const Args& args) {
    // CLI11 would take `--csv --pixels 8` as a --csv without a value and a stray 8, and `--pixels
    // 8 --pixels 9` as the last; the contract names the mistake, so the pairs are checked first.
    std::vector<std::string> pairs;
    std::map<std::string, int> seen;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& arg = args[i];
        const std::size_t eq = arg.find('=');
        const std::string name = arg.rfind("--", 0) == 0 ? arg.substr(0, eq) : "";
        const CLI::Option* option = name.empty() ? nullptr : app_.get_option_no_throw(name);
        if (!option) throw InputError("unknown option '" + arg + "' (see --help)");
        if (option->get_expected_max() == 0) {
            if (eq != std::string::npos) throw InputError(name + " takes no value");
            pairs.push_back(name);
            continue;
        }
        if (seen[name]++) throw InputError(name + " given twice");
        if (eq == std::string::npos) {
            if (i + 1 >= args.size()) throw InputError(name + " needs a value");
            // A value starting with "--" goes as --csv=--x.
            if (args[i + 1].rfind("--", 0) == 0)
                throw InputError(name + " needs a value, got the option '" + args[i + 1] + "'");
            pairs.insert(pairs.end(), {name, args[++i]});
        } else if (eq + 1 == arg.size()) {
            pairs.insert(pairs.end(), {name, ""});  // CLI11 reads `--x=` as no value
        } else {
            pairs.push_back(arg);
        }
    }
    return cli::parse(app_, pairs);
}

}  // namespace normgen::cli
