// `normgen run`: one line (or several back to back) through the pin-level model (or the Verilated
// device in its slot) with the Fig. 5 driver and every checker, or through the TLM model
// (tb::run_session, app/run/session.hpp).
#include "app/common/device_options.hpp"
#include "app/common/device_request.hpp"
#include "app/run/session.hpp"
#include "output/standard_output.hpp"
#include "coverage/output.hpp"

namespace normgen::cli {

namespace {
// The driver commits one protocol misuse on the first line on purpose (tb::plan_misuse, docs/misuse.md).
void add_misuse_options(CommandLine& c) {
    const char* const group = "Protocol misuse";
    c.value("--misuse", "KIND",
            "the driver commits one protocol misuse on the first line, then runs the --repeat clean lines "
            "(docs/misuse.md): reset-mid-line, start-while-busy, load-while-busy, start-without-load (a second "
            "Start with no load; 2^K strobes from the wrapped counter 14), clock-stopped, load-held-low, "
            "overlapping-writes",
            group);
    c.value("--misuse-after", "S", "commit it after S strobes of the line (default 5; below the strobes)", group);
    c.value("--stop-cycles", "K", "clock-stopped: periods clock 32 stays stopped (default 4)", group);
    c.value("--reset-after", "S", "the same as --misuse reset-mid-line --misuse-after S", group);
}

// Propagation delays and timing checks (tb::apply_delay_options, docs/timing.md).
void add_delay_options(CommandLine& c) {
    const char* const group = "Delays and timing checks";
    c.value("--delays", "zero|typical",
            "block propagation delays: zero (cycle view, default) or the typical 74LS figures of docs/timing.md "
            "(gate 10, flip-flop 25, counter 16, register 21, mux 15, multiplier 100, adder 58 ns at W=16)",
            group);
    c.value("--delay", "TYPE=TIME[,...]",
            "override one block type: gate, flip-flop, counter, register, mux, multiplier, adder; TIME like 10ns, "
            "2.5ns, 800ps (bare number: ns)",
            group);
    c.value("--timing-limits", "K=TIME[,...]",
            "timing checks: setup, hold (window around every write / count / strobe edge), pulse (narrower pulses "
            "on 34-37 are glitches); default 0 with zero delays (same-instant races only), else 20/5/20 ns",
            group);
}

void add_options(CommandLine& c) {
    add_device_options(c);
    add_line_options(c);
    add_setup_options(c);
    c.value("--clock-ns", "P",
            "period of clock 32 in ns, a multiple of 0.002 (default 100; with --delays/--delay, the shortest period "
            "their paths allow)");
    c.value("--repeat", "K",
            "run the line K times back to back, no reset between (default 1; at most " +
                std::to_string(tb::max_recorded_normals) + " normals per run, a line counting 16 more)");
    c.value("--lines", "FILE",
            "instead of --na/--nb, every line of FILE back to back, one row 'ax,ay,az bx,by,bz' each (# comments), of "
            "--pixels pixels (a count is --repeat; write ./K for a file named K)");
    c.value("--vcd", "FILE",
            "FILE.vcd: every pin, net and block output (timescale 1 ps), and FILE.gtkw, a GTKWave session: "
            "gtkwave FILE.vcd FILE.gtkw");
    c.value("--gtkw-view", "first-line|whole",
            "what FILE.gtkw opens on: the first line's loads, Start and first strobes, markers at Start and 35's "
            "fall (default), or the whole run");
    c.value("--csv", "FILE", "per-pixel CSV of the first line (docs/csv-format.md)");
    add_report_options(c);
    add_misuse_options(c);
    add_delay_options(c);
    const char* const group = "Model";
    c.value("--model", "pin|tlm|rtl",
            "pin-level model with the Fig. 5 driver (default), the TLM-2.0 model through its register map "
            "(docs/tlm.md), or the generated Verilog, Verilated, on the same pins (zero delays; cache "
            "NORMGEN_RTL_CACHE, docs/rtl.md)",
            group);
    c.value("--quantum-ns", "Q", "--model tlm: run the initiator decoupled with this global quantum", group);
    c.value("--coverage", "FILE", "write the run's functional coverage to FILE, UCIS XML (docs/coverage.md)");
}

}  // namespace

int command_run(const Args& args) {
    CommandLine o("normgen run",
                  "Runs the pin-level model of UA 18419 U through the Fig. 5 sequence and checks every normal\n"
                  "bit-exactly against the reference arithmetic and the 34/35 handshake.\n"
                  "Exit status: 0 every check held, 1 a scoreboard or protocol check failed, 2 bad input,\n"
                  "3 internal error.");
    add_options(o);
    if (const auto done = o.parse(args)) return *done;
    const tb::RunRequest request = tb::run_request(o);
    const coverage::CommandCoverage coverage(o.value("--coverage"));
    return coverage.finish(tb::run_session(request, output::report_stream(o.flag("--quiet"))));
}

}  // namespace normgen::cli
