// `normgen run`: one line (or several back to back) through the pin-level model (or the Verilated
// device in its slot) with the Fig. 5 driver and every checker, or through the TLM model
// (tb::run_session, app/run/session.hpp). Its options are declared in app/run/options.cpp.
#include "app/run/options.hpp"
#include "app/run/session.hpp"
#include "coverage/output.hpp"
#include "output/standard_output.hpp"

namespace normgen::cli {

int command_run(const Args& args) {
    Command c("normgen run",
              "Runs the pin-level model of UA 18419 U through the Fig. 5 sequence and checks every normal\n"
              "bit-exactly against the reference arithmetic and the 34/35 handshake.\n"
              "Exit status: 0 every check held, 1 a scoreboard or protocol check failed, 2 bad input,\n"
              "3 internal error.");
    tb::RunOptions o;
    add_run_options(c, o);
    return c.run(args, [&] {
        const tb::RunRequest request = tb::run_request(o);
        const coverage::CommandCoverage coverage(o.coverage);
        return coverage.finish(tb::run_session(request, output::report_stream(o.report.quiet)));
    });
}

}  // namespace normgen::cli
