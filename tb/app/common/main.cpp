// normgen: the command-line front end. libsystemc provides main() and calls sc_main().
#include <systemc>

#include <cstdlib>
#include <exception>
#include <functional>
#include <iostream>
#include <string>

#include "app/common/commands.hpp"
#include "app/common/error_line.hpp"
#include <normgen/ref/input_error.hpp>
#include "output/output_set.hpp"
#include "app/common/report_handler.hpp"
#include "output/standard_output.hpp"

namespace {
using namespace normgen;

// The SystemC banner would precede every report; it reads this variable when the kernel starts.
const bool banner_disabled = setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 0) == 0;

const struct {
    std::string name;
    int (*run)(const cli::Args&);
    const char* summary;
} commands[] = {
    {"run", cli::command_run, "one line through the pin-level model, with scoreboards (and VCD, CSV)"},
    {"ref", cli::command_ref, "one line through the reference arithmetic (no simulation)"},
    {"sweep", cli::command_sweep, "bit-width exploration: accuracy and cost over a grid (docs/exploration.md)"},
    {"widths", cli::command_widths,
     "which W and C for n pixels: certified by a proven bound, and unbroken by a search"},
    {"compare", cli::command_compare, "seeded random lines through the TLM and the pin-level model; any difference"},
    {"netlist", cli::command_netlist, "every leaf port of the elaborated device and the signal it is bound to"},
    {"render", cli::command_render, "a shaded surface, every span through the device (docs/render.md)"},
    {"verilog", cli::command_verilog,
     "synthesizable Verilog of the device, read from the pin-level model (docs/rtl.md)"},
};

void print_usage(std::ostream& out) {
    out << "usage: normgen COMMAND [options]   (normgen COMMAND --help for its options)\n\ncommands:\n";
    for (const auto& c : commands) out << "  " << c.name << std::string(10 - c.name.size(), ' ') << c.summary << '\n';
    out << "\nnormgen help COMMAND, normgen COMMAND -h: its options; normgen --version\n";
}

// The exit-code contract around `body` (`who` is "normgen run"): its code once standard output is
// written (a lost report is not a success), 2 and one line for bad input (its fields told as options
// by the command, cli::Command::run), 3 for anything else.
int guarded(const std::string& who, const std::function<int()>& body) {
    try {
        const int code = body();
        output::finish_standard_output();
        return code;
    } catch (const InputError& e) {
        std::cerr << who << ": error: " << cli::one_line(e.what()) << '\n';
        return 2;
    } catch (const std::exception& e) {
        // Not an input the checks should have let through: say so rather than abort.
        std::cerr << who << ": internal error: " << cli::one_line(e.what()) << '\n';
        return 3;
    }
}
}  // namespace

int sc_main(int argc, char* argv[]) {
    (void)banner_disabled;
    const std::string first = argc >= 2 ? argv[1] : "";
    if (first == "--version" || first == "-V")
        return guarded("normgen", [] {
            std::cout << "normgen " << NORMGEN_VERSION << " (SystemC " << sc_core::sc_release() << ")\n";
            return 0;
        });
    if (argc < 2) {
        print_usage(std::cerr);
        return 2;
    }
    if (first == "--help" || first == "-h" || (first == "help" && argc == 2))
        return guarded("normgen", [] {
            print_usage(std::cout);
            return 0;
        });
    // `help CMD` is `CMD --help`; `-h` is `--help`.
    const std::string name = first == "help" ? argv[2] : first;
    cli::Args args = first == "help" ? cli::Args{"--help"} : cli::Args(argv + 2, argv + argc);
    for (std::string& a : args)
        if (a == "-h") a = "--help";
    for (const auto& c : commands) {
        if (name != c.name) continue;
        tb::install_report_handler();
        output::announce_written_files(true);
        return guarded("normgen " + name, [&] { return c.run(args); });
    }
    std::cerr << "normgen: error: unknown command '" << cli::one_line(name) << "'\n";
    print_usage(std::cerr);
    return 2;
}
