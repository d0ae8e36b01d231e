// normgen: the command-line front end. libsystemc provides main() and calls sc_main().
#include <systemc>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "error_line.hpp"
#include "input_error.hpp"
#include "output_set.hpp"
#include "report_handler.hpp"
#include "standard_output.hpp"

namespace {
using normgen::cli::Command;

// The SystemC banner would precede every report; it reads this variable when the kernel starts.
const bool banner_disabled = setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 0) == 0;

const Command commands[] = {
    {"run", normgen::cli::command_run, "one line through the pin-level model, with scoreboards (and VCD, CSV)"},
    {"ref", normgen::cli::command_ref, "one line through the reference arithmetic (no simulation)"},
    {"sweep", normgen::cli::command_sweep, "bit-width exploration: accuracy and cost over a grid (docs/exploration.md)"},
    {"widths", normgen::cli::command_widths, "which W and C for n pixels: certified by a proven bound, and unbroken by a search"},
    {"compare", normgen::cli::command_compare, "seeded random lines through the TLM and the pin-level model; any difference"},
    {"netlist", normgen::cli::command_netlist, "every leaf port of the elaborated device and the signal it is bound to"},
    {"render", normgen::cli::command_render, "a shaded surface, every span through the device (docs/render.md)"},
    {"verilog", normgen::cli::command_verilog, "synthesizable Verilog of the device, read from the pin-level model (docs/rtl.md)"},
};

void print_usage(std::ostream& out) {
    out << "usage: normgen COMMAND [options]   (normgen COMMAND --help for its options)\n\ncommands:\n";
    for (const auto& c : commands) out << "  " << c.name << std::string(10 - std::strlen(c.name), ' ') << c.summary << '\n';
    out << "\nnormgen help COMMAND, normgen COMMAND -h: its options; normgen --version\n";
}

bool is_help(const char* arg) { return std::strcmp(arg, "--help") == 0 || std::strcmp(arg, "-h") == 0; }
}  // namespace

int sc_main(int argc, char* argv[]) {
    (void)banner_disabled;
    if (argc >= 2 && (std::strcmp(argv[1], "--version") == 0 || std::strcmp(argv[1], "-V") == 0)) {
        std::cout << "normgen " << NORMGEN_VERSION << " (SystemC " << sc_core::sc_release() << ")\n";
        return 0;
    }
    // `help CMD` is `CMD --help`.
    std::vector<std::string> rest(argv + std::min(argc, 2), argv + argc);
    const char* command = argc >= 2 ? argv[1] : "";
    if (argc >= 3 && std::strcmp(argv[1], "help") == 0) {
        command = argv[2];
        rest = {"--help"};
    }
    if (argc < 2 || is_help(argv[1]) || (std::strcmp(argv[1], "help") == 0 && argc == 2)) {
        print_usage(argc < 2 ? std::cerr : std::cout);
        if (argc < 2) return 2;
        try {
            normgen::output::finish_standard_output();
        } catch (const normgen::InputError& e) {
            std::cerr << "normgen: error: " << e.what() << '\n';
            return 2;
        }
        return 0;
    }
    normgen::tb::install_report_handler();
    normgen::output::announce_written_files(true);
    normgen::cli::Args args;
    for (const std::string& a : rest) args.push_back(a == "-h" ? "--help" : a);
    for (const auto& c : commands) {
        if (std::strcmp(command, c.name) != 0) continue;
        try {
            const int code = c.run(args);
            normgen::output::finish_standard_output();  // a lost report is not a success
            return code;
        } catch (const normgen::InputError& e) {
            std::cerr << "normgen " << c.name << ": error: " << normgen::cli::one_line(normgen::cli::option_message(e)) << '\n';
            return 2;
        } catch (const std::exception& e) {
            // Not an input the checks above should have let through: say so rather than abort.
            std::cerr << "normgen " << c.name << ": internal error: " << normgen::cli::one_line(e.what()) << '\n';
            return 3;
        }
    }
    std::cerr << "normgen: error: unknown command '" << normgen::cli::one_line(command) << "'\n";
    print_usage(std::cerr);
    return 2;
}
