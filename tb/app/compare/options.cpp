#include "app/compare/options.hpp"

#include "app/common/clock_request.hpp"

namespace normgen::cli {

namespace {
constexpr long long most_lines = 10000000, default_max_pixels = 1024;

const NumberOption clock_ns_option = tb::clock_ns_declaration("period of clock 32 in ns, a multiple of 0.002");
const NumberOption quantum_ns_option =
    tb::quantum_ns_declaration("run the TLM model's initiator decoupled with this quantum, ns");
const FlagOption compare_quiet_option{"--quiet", "no report on standard output; errors and the exit code stay"};
}  // namespace

const IntegerOption compare_lines_option{
    "--lines",
    "K",
    "random lines (lines x --max-pixels at most " + std::to_string(tb::max_compared_normals) + ")",
    1,
    most_lines,
    1000,
    "",
    "",
    Checked::by_request};
const IntegerOption compare_seed_option{"--seed", "S", "random seed", 0, 1LL << 62, 1};
const IntegerOption min_pixels_option{
    "--min-pixels",     "N", "pixel counts log-uniform in [N, --max-pixels]", 3, tb::max_compared_normals, 3, "", "",
    Checked::by_request};
const IntegerOption max_pixels_option{"--max-pixels",
                                      "M",
                                      "pixel counts log-uniform in [--min-pixels, M] (at most the largest line "
                                      "counter 14 holds)",
                                      3,
                                      tb::max_compared_normals,
                                      default_max_pixels,
                                      "",
                                      "",
                                      Checked::by_request};
const IntegerOption show_option{"--show", "D", "differences printed", 0, 1000000, 10};
const NumberOption compare_reset_fraction_option{"--reset-fraction", "F", "share of lines reset mid-way", 0, 1,
                                                 tb::Lower::closed,  0.05};

void add_compare_options(Command& c, tb::CompareOptions& o) {
    add_device_options(c, o.device);
    c.add(compare_lines_option, o.lines);
    c.add(compare_seed_option, o.seed);
    c.add(min_pixels_option, o.min_pixels);
    c.add(max_pixels_option, o.max_pixels);
    c.add(clock_ns_option, o.clock_ns);
    c.add(quantum_ns_option, o.quantum_ns);
    c.add(compare_reset_fraction_option, o.reset_fraction);
    c.add(show_option, o.show);
    c.add(compare_quiet_option, o.quiet);
    c.add(coverage_option, o.coverage);
}

}  // namespace normgen::cli
