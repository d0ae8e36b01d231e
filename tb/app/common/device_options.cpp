#include "app/common/device_options.hpp"

#include "app/common/device_request.hpp"

namespace normgen::cli {

void add_device_options(CommandLine& c) {
    const char* const group = "Device";
    c.value("--variant", "patent|corrected", "preset of every open-point switch (default corrected)", group);
    for (const tb::IntegerOption* option : {&tb::width_option, &tb::cos_width_option})
        c.value(option->name, option->value_name, option->help_text(), group);
    c.value("--rounding", "truncate|nearest",
            "product bits into the adder (preset: patent truncate, corrected nearest)", group);
    c.value("--carry-in", "0|1", "adder carry-in, OP1 (preset: patent 0, corrected 1)", group);
    c.value(tb::counter_width_option.name, tb::counter_width_option.value_name, tb::counter_width_option.help_text(),
            group);
    c.value("--ff-set", "grounded|inactive", "S inputs of flip-flops 39/41, OP3", group);
    c.value("--ff41-d", "q|qn", "D of flip-flop 41 from Q or inverted Q of 39, OP4", group);
    c.value("--mux-select", "text|working", "what 35 = 0 selects in multiplexers 44/47, OP5", group);
    c.value("--start-edge", "falling|rising", "edge of pin 31 that sets flip-flop 39, OP6", group);
    c.value("--pin27-wiring", "description|claim", "registers written by pin 27, OP8", group);
    c.value("--counter-load", "n-2|n-3", "value loaded into counter 14, OP9", group);
}

void add_line_options(CommandLine& c) {
    const char* const group = "Line";
    c.value("--na", "X,Y,Z", "normal at the first pixel (default 0,0,1)", group);
    c.value("--nb", "X,Y,Z", "normal at the last pixel (default 1,0,0)", group);
    c.value("--pixels", "N", "pixels in the line, >= 3 (default 16)", group);
}

void add_setup_options(CommandLine& c) {
    const char* const group = "Set-up";
    c.value("--setup", "exact|device",
            "what loads N(0), N(1), cos phi (and k, reloads): the double-precision set-up, or the "
            "bit-accurate set-up unit of docs/setup-unit.md (default exact)",
            group);
    c.value("--setup-guard-bits", "G",
            "with --setup device: the unit's guard bits, 0..58 (default: the fewest giving "
            "1/32 LSB beyond rounding at the widths)",
            group);
}

void add_report_options(CommandLine& c) {
    c.value("--rows", "R", "rows printed, 0 for none (default 40)");
    c.value("--target-shade8", "S",
            "the closing verdict's accuracy target: worst error in 8-bit shade LSB, (0, 255] "
            "(default 0.5, as normgen widths; the exit code does not depend on it)");
    c.flag("--quiet", "no report on standard output, no 'wrote FILE' lines; errors and the exit code stay");
}

}  // namespace normgen::cli
