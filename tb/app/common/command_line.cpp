#include "app/common/command_line.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <iostream>
#include <regex>

#include "app/common/field_text.hpp"
#include <normgen/ref/input_error.hpp>
#include "output/standard_output.hpp"

namespace normgen::cli {

namespace {
// CLI11 would take `--csv --pixels 8` as a --csv without a value and a stray 8, `--pixels 8
// --pixels 9` as the last and `--flag=1` as a set flag; the contract names the mistake, so the
// pairs are checked first, for every command alike.
std::vector<std::string> checked_pairs(const CLI::App& app, const Args& args) {
    std::vector<std::string> pairs;
    std::map<std::string, int> seen;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& arg = args[i];
        const std::size_t eq = arg.find('=');
        const std::string name = arg.rfind("--", 0) == 0 ? arg.substr(0, eq) : "";
        const CLI::Option* option = name.empty() ? nullptr : app.get_option_no_throw(name);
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
    return pairs;
}
}  // namespace

std::optional<int> parse(CLI::App& app, const Args& args) {
    const std::vector<std::string> pairs = checked_pairs(app, args);
    // --help anywhere is the help, whatever else is given (a value is checked only when parsed).
    if (std::find(pairs.begin(), pairs.end(), "--help") != pairs.end()) {
        std::cout << app.help();
        output::finish_standard_output();
        return 0;
    }
    std::vector<std::string> reversed(pairs.rbegin(), pairs.rend());  // CLI11 takes them last first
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

CLI::Validator number_in(const std::string& name, double min, double max, tb::Lower lower) {
    const std::string range =
        std::string(lower == tb::Lower::open ? "(" : "[") + tb::real_text(min) + ", " + tb::real_text(max) + "]";
    return CLI::Validator(
        [=](std::string& text) {
            text = tb::exact_text(tb::parse_number(name, text, min, max, lower));
            return std::string();
        },
        "in " + range);
}

CLI::Validator integer_in(const std::string& name, long long min, long long max) {
    return CLI::Validator(
        [=](std::string& text) {
            try {
                text = std::to_string(tb::parse_integer(name, text, min, max));
            } catch (const FieldError& e) {
                throw InputError(e.what());  // named by its option already
            }
            return std::string();
        },
        "in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
}

CLI::Validator integer_text(const std::string& name) {
    return CLI::Validator(
        [=](std::string& text) {
            char* end = nullptr;
            errno = 0;
            const long long value = std::strtoll(text.c_str(), &end, 10);
            if (text.empty() || *end != '\0' || errno == ERANGE)
                throw InputError(name + " must be an integer, got '" + text + "'");
            text = std::to_string(value);
            return std::string();
        },
        "an integer");
}

std::string command_text(const std::string& program, const Args& args) {
    std::string line = program;
    for (const auto& a : args) line += " " + a;
    return line;
}

namespace {
class CuratedFormatter : public CLI::Formatter {
public:
    std::string make_option_opts(const CLI::Option* opt) const override {
        if (!opt->get_option_text().empty()) return " " + opt->get_option_text();
        if (opt->get_type_size() == 0) return "";
        const std::string type = opt->get_type_name();
        return " " + type.substr(0, type.find(':'));
    }
    std::string make_option_desc(const CLI::Option* opt) const override {
        std::string text = opt->get_description();
        const std::string fallback = opt->get_default_str();
        if (!fallback.empty() && text.find("(default") == std::string::npos) text += " (default " + fallback + ")";
        if (opt->get_required()) text += " (required)";
        return text;
    }
};
}  // namespace

void curate_help(CLI::App& app, const std::string& program) {
    app.name(program);
    app.set_help_flag("--help", "this help");
    app.formatter(std::make_shared<CuratedFormatter>());
}

Command::Command(const std::string& program, const std::string& description) : app_(description, program) {
    curate_help(app_, program);
}

CLI::Option* Command::declare(CLI::Option* option, const std::string& name, const std::string& field) {
    option_of_field_[field] = name;
    return option->group(group_);
}

CLI::Option* Command::add(const FlagOption& option, bool& slot) {
    return declare(app_.add_flag(option.name, slot, option.help), option.name, field_of(option.name, ""));
}

CLI::Option* Command::add(const TextOption& option, std::optional<std::string>& slot) {
    return declare(app_.add_option(option.name, slot, option.help_text())->option_text(option.value_name), option.name,
                   field_of(option.name, option.field));
}

CLI::Option* Command::add(const IntegerOption& option, std::optional<long long>& slot) {
    const bool now = option.checked == Checked::when_parsed;
    return declare(app_.add_option(option.name, slot, option.help_text())
                       ->option_text(option.value_name)
                       ->transform(now ? integer_in(option.name, option.min, option.max) : integer_text(option.name)),
                   option.name, field_of(option.name, option.field));
}

CLI::Option* Command::add(const NumberOption& option, std::optional<double>& slot) {
    return declare(app_.add_option(option.name, slot, option.help_text())
                       ->option_text(option.value_name)
                       ->transform(number_in(option.name, option.min, option.max, option.lower)),
                   option.name, field_of(option.name, option.field));
}

int Command::run(const Args& args, const std::function<int()>& body) {
    if (const auto done = parse(args)) return *done;
    return telling(body);
}

std::string Command::told(const InputError& error) const {
    std::string text = error.what();
    if (const auto* fields = dynamic_cast<const FieldError*>(&error))
        for (const std::string& field : fields->fields()) {
            const auto option = option_of_field_.find(field);
            if (option == option_of_field_.end()) continue;  // no option of this command sets it
            const std::regex whole("(^|[^A-Za-z0-9_-])" + field + "(?![A-Za-z0-9_-])");
            text = std::regex_replace(text, whole, "$1" + option->second, std::regex_constants::format_first_only);
        }
    return text;
}

}  // namespace normgen::cli
