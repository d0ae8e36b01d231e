// `normgen compare`: the same seeded random lines through the TLM model and, behind the
// transactor, the pin-level model, in one simulation; any difference in a normal, a strobe time,
// 35's fall or STATUS is reported. Exit 0 identical, 1 a difference, 2 bad input.
#include "app/compare/session.hpp"
#include "coverage/output.hpp"
#include "output/standard_output.hpp"

namespace normgen::cli {

int command_compare(const Args& args) {
    Command c("normgen compare",
              "Runs seeded random lines (unit and near-parallel normals, idle gaps of every clock phase, some\n"
              "reset mid-line) through the TLM model and the pin-level model behind the TLM-to-pin transactor,\n"
              "with the same TLM test sequence, and compares every normal bit-exactly and every 34 strobe and\n"
              "35 fall to the picosecond (docs/tlm.md).\n"
              "Exit status: 0 no difference, 1 a difference, 2 bad input, 3 internal error.");
    tb::CompareOptions o;
    add_compare_options(c, o);
    return c.run(args, [&] {
        const tb::CompareRequest request = tb::compare_request(o);
        const coverage::CommandCoverage coverage(o.coverage);
        return coverage.finish(tb::compare_session(request, output::report_stream(o.quiet)));
    });
}

}  // namespace normgen::cli
