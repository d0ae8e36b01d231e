// `normgen compare`: the same seeded random lines through the TLM model and, behind the
// transactor, the pin-level model, in one simulation; any difference in a normal, a strobe time,
// 35's fall or STATUS is reported. Exit 0 identical, 1 a difference, 2 bad input.
#include "app/compare/session.hpp"
#include "app/common/device_options.hpp"
#include "output/standard_output.hpp"
#include "coverage/output.hpp"

namespace normgen::cli {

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
    o.value("--coverage", "FILE", "write the run's functional coverage to FILE, UCIS XML (docs/coverage.md)");
    if (const auto done = o.parse(args)) return *done;
    const tb::CompareRequest request = tb::compare_request(o);
    const coverage::CommandCoverage coverage(o.value("--coverage"));
    return coverage.finish(tb::compare_session(request, output::report_stream(o.flag("--quiet"))));
}

}  // namespace normgen::cli
