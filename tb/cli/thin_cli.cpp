#include "thin_cli.hpp"

#include <iostream>
#include <string>

#include "input_error.hpp"
#include "output_set.hpp"
#include "standard_output.hpp"

namespace normgen::cli {

std::optional<int> parse_thin(CLI::App& app, const Args& args) {
    std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them last first
    try {
        app.parse(reversed);
    } catch (const CLI::CallForHelp&) {
        std::cout << app.help();
        output::finish_standard_output();
        return 0;
    } catch (const CLI::ParseError& e) {
        std::string message = e.what();
        for (char& c : message)
            if (c == '\n' || c == '\r') c = ' ';
        std::cerr << "normgen " << app.get_name() << ": error: " << message << '\n';
        return 2;
    }
    return std::nullopt;
}

std::string command_text(const std::string& program, const Args& args) {
    std::string line = program;
    for (const auto& a : args) line += " " + a;
    return line;
}

std::ostream& report_out(bool quiet) {
    static std::ostream nowhere(nullptr);  // no buffer: every write is dropped
    output::announce_written_files(!quiet);
    return quiet ? nowhere : std::cout;
}

void check_stdout(const char* what) {
    try {
        output::finish_standard_output();
    } catch (const InputError& e) {
        throw InputError(std::string("writing ") + what + ": " + e.what());
    }
}

}  // namespace normgen::cli
