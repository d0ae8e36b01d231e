#include "app/common/device_options.hpp"

#include <normgen/ref/device_config.hpp>
#include <normgen/ref/fixed_point.hpp>

namespace normgen::cli {

namespace {
const DeviceConfig defaults;  // every preset's widths
}  // namespace

const TextOption rounding_option{"--rounding", "truncate|nearest",
                                 "product bits into the adder (preset: patent truncate, corrected nearest)"};
const TextOption ff_set_option{"--ff-set", "grounded|inactive", "S inputs of flip-flops 39/41, OP3", std::nullopt,
                               "flip_flop_set"};
const TextOption ff41_d_option{"--ff41-d", "q|qn", "D of flip-flop 41 from Q or inverted Q of 39, OP4", std::nullopt,
                               "ff41_data"};
const TextOption mux_select_option{"--mux-select", "text|working", "what 35 = 0 selects in multiplexers 44/47, OP5"};
const TextOption start_edge_option{"--start-edge", "falling|rising", "edge of pin 31 that sets flip-flop 39, OP6"};
const TextOption pin27_wiring_option{"--pin27-wiring", "description|claim", "registers written by pin 27, OP8"};
const TextOption counter_load_option{"--counter-load", "n-2|n-3", "value loaded into counter 14, OP9"};

const TextOption na_option{"--na", "X,Y,Z", "normal at the first pixel", "0,0,1"};
const TextOption nb_option{"--nb", "X,Y,Z", "normal at the last pixel", "1,0,0"};
const IntegerOption pixels_option{"--pixels",
                                  "N",
                                  "pixels in the line, at most the largest line counter 14 holds",
                                  3,
                                  tb::max_recorded_normals,
                                  16,
                                  "",
                                  "",
                                  Checked::by_request};

const TextOption setup_option{"--setup", "exact|device",
                              "what loads N(0), N(1), cos phi (and k, reloads): the double-precision set-up, or "
                              "the bit-accurate set-up unit of docs/setup-unit.md",
                              "exact"};
const IntegerOption setup_guard_bits_option{
    "--setup-guard-bits",
    "G",
    "with --setup device: the unit's guard bits",
    0,
    58,  // the unit checks the tighter bound of the widths given
    std::nullopt,
    "",
    "the fewest giving 1/32 LSB beyond rounding at the widths"};  // the unit checks the tighter bound of the widths given

const IntegerOption rows_option{"--rows", "R", "rows printed, 0 for none", 0, 1LL << 40, 40};
const NumberOption target_shade8_option{
    "--target-shade8",
    "S",
    "the closing verdict's accuracy target (as normgen widths; the exit code does not depend on it): worst "
    "error in 8-bit shade LSB",
    0,
    255,
    tb::Lower::open,
    0.5};
const FlagOption quiet_option{"--quiet",
                              "no report on standard output, no 'wrote FILE' lines; errors and the exit code stay"};

const TextOption variant_option{"--variant", "patent|corrected", "preset of every open-point switch", "corrected"};
const IntegerOption width_option{
    "--width", "W", "normal registers and adders, bits", ref::min_width, ref::max_width, defaults.arith.width};
const IntegerOption cos_width_option{
    "--cos-width", "C", "register 13 (cos phi), bits", ref::min_width, ref::max_width, defaults.arith.cos_width};
const IntegerOption carry_in_option{"--carry-in", "0|1", "adder carry-in, OP1 (preset: patent 0, corrected 1)", 0, 1,
                                    std::nullopt};
const IntegerOption counter_width_option{
    "--counter-width", "K", "counter 14, bits", ref::min_counter_width, ref::max_counter_width, defaults.counter_width};
const TextOption lines_file_option{"--lines", "FILE",
                                   "lines, one row 'ax,ay,az bx,by,bz' each (# comments), of --pixels pixels, "
                                   "instead of --na/--nb"};

const TextOption coverage_option{"--coverage", "FILE",
                                 "write the run's functional coverage to FILE, UCIS XML (docs/coverage.md)"};

const IntegerOption threads_option{"--threads",  "T", "worker threads", 1, tb::max_threads,
                                   std::nullopt, "",  "all cores"};

void add_device_options(Command& c, tb::DeviceOptions& o) {
    c.group("Device");
    c.add(variant_option, o.variant);
    c.add(width_option, o.width);
    c.add(cos_width_option, o.cos_width);
    c.add(rounding_option, o.rounding);
    c.add(carry_in_option, o.carry_in);
    c.add(counter_width_option, o.counter_width);
    c.add(ff_set_option, o.ff_set);
    c.add(ff41_d_option, o.ff41_d);
    c.add(mux_select_option, o.mux_select);
    c.add(start_edge_option, o.start_edge);
    c.add(pin27_wiring_option, o.pin27_wiring);
    c.add(counter_load_option, o.counter_load);
    c.group("Options");
}

void add_line_options(Command& c, tb::LineOptions& o) {
    c.group("Line");
    c.add(na_option, o.na);
    c.add(nb_option, o.nb);
    c.add(pixels_option, o.pixels);
    c.group("Options");
}

void add_setup_options(Command& c, tb::SetupOptions& o) {
    c.group("Set-up");
    c.add(setup_option, o.setup);
    c.add(setup_guard_bits_option, o.setup_guard_bits);
    c.group("Options");
}

void add_report_options(Command& c, tb::ReportOptions& o) {
    c.add(rows_option, o.rows);
    c.add(target_shade8_option, o.target_shade8);
    c.add(quiet_option, o.quiet);
}

}  // namespace normgen::cli
