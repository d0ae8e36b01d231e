// `normgen compare`: the same seeded random lines through the TLM model and, behind the
// transactor, the pin-level model, in one simulation; any difference in a normal, a strobe time,
// 35's fall or STATUS is reported. Exit 0 identical, 1 a difference, 2 bad input.
#include <algorithm>
#include <iostream>

#include "commands.hpp"
#include "delay_options.hpp"
#include "device_options.hpp"
#include "input_error.hpp"
#include "compare_session.hpp"
#include "thin_cli.hpp"
#include "supported_config.hpp"

namespace normgen::cli {

namespace {
// Both models' outcomes are kept: 4.2 M normals measured 0.3 GB and 24 s, so this bound ~1.3 GB.
constexpr long long max_compared_normals = 1LL << 24;

}  // namespace

int command_compare(const Args& args) {
    CommandLine o("normgen compare",
                  "Runs seeded random lines (unit and near-parallel normals, idle gaps of every clock phase, some\n"
                  "reset mid-line) through the TLM model and the pin-level model behind the TLM-to-pin transactor,\n"
                  "with the same TLM test sequence, and compares every normal bit-exactly and every 34 strobe and\n"
                  "35 fall to the picosecond (docs/tlm.md).\n"
                  "Exit status: 0 no difference, 1 a difference, 2 bad input, 3 internal error.");
    add_device_options(o);
    o.value("--lines", "K", "random lines, 1..10000000, lines x max-pixels <= 2^24 (default 1000)");
    o.value("--seed", "S", "random seed (default 1)");
    o.value("--min-pixels", "N", "pixel counts log-uniform in [N, --max-pixels] (default 3)");
    o.value("--max-pixels", "M", "pixel counts log-uniform in [--min-pixels, M] (default 1024)");
    o.value("--clock-ns", "P", "period of clock 32 in ns, a multiple of 0.002 (default 100)");
    o.value("--quantum-ns", "Q", "run the TLM model's initiator decoupled with this quantum");
    o.value("--reset-fraction", "F", "share of lines reset mid-way, 0..1 (default 0.05)");
    o.value("--show", "D", "differences printed (default 10)");
    o.flag("--quiet", "no report on standard output; errors and the exit code stay");
    if (const auto done = o.parse(args)) return *done;
    const DeviceConfig config = parse_device_config(o);
    if (const std::string why = tlm_model::unsupported_reason(config); !why.empty())
        throw InputError("the TLM model does not imitate a device that cannot work (" + why +
                         "); compare a working configuration, e.g. --variant corrected --carry-in 0 --counter-load n-2");
    tb::CompareJob job;
    tb::RandomLineOptions& random = job.lines;
    const long long most = std::min(config.max_pixels(), max_compared_normals);
    const std::string up_to = most == config.max_pixels() ? "the largest line counter 14 holds" : "the normals compare keeps";
    random.min_pixels = o.integer("--min-pixels", 3, 3, most, "up to " + up_to);
    random.max_pixels = o.integer("--max-pixels", std::clamp(1024LL, random.min_pixels, most), random.min_pixels, most,
                                  "from --min-pixels up to " + up_to);
    // Both initiators keep every normal: bound the worst case, every line of --max-pixels.
    random.count = o.integer("--lines", 1000, 1, std::max(1LL, std::min(10000000LL, max_compared_normals / random.max_pixels)),
                             "at most " + std::to_string(max_compared_normals) + " normals of --max-pixels lines");
    random.seed = static_cast<unsigned long long>(o.integer("--seed", 1, 0, 1LL << 62));
    random.reset_fraction = o.real("--reset-fraction", 0.05, 0.0, 1.0, CommandLine::Lower::closed);
    job.shown = static_cast<std::size_t>(o.integer("--show", 10, 0, 1000000));
    tb::TlmBenchOptions& options = job.bench;
    options.config = config;
    options.clock_period = sc_core::sc_time(parse_clock_ns(o), sc_core::SC_NS);
    if (o.has("--quantum-ns")) options.quantum = parse_quantum(o);

    return tb::compare_session(job, report_out(o.flag("--quiet")));
}

}  // namespace normgen::cli
