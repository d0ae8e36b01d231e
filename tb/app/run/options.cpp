#include "app/run/options.hpp"

#include <string>

#include "app/common/clock_request.hpp"
#include "app/run/misuse_plan.hpp"

namespace normgen::cli {

namespace {
const NumberOption clock_ns_option = tb::clock_ns_declaration(
    "period of clock 32 in ns, a multiple of 0.002 (with --delays/--delay: the shortest period their paths allow "
    "unless given)");
const NumberOption quantum_ns_option =
    tb::quantum_ns_declaration("--model tlm: run the initiator decoupled with this global quantum");

const TextOption lines_option{"--lines", "FILE",
                              "instead of --na/--nb, every line of FILE back to back, one row 'ax,ay,az bx,by,bz' each "
                              "(# comments), of --pixels pixels (a count is --repeat; write ./K for a file named K)"};
const TextOption vcd_option{"--vcd", "FILE",
                            "FILE.vcd: every pin, net and block output (timescale 1 ps), and FILE.gtkw, a GTKWave "
                            "session: gtkwave FILE.vcd FILE.gtkw"};
const TextOption csv_option{"--csv", "FILE", "per-pixel CSV of the first line (docs/csv-format.md)"};

const TextOption misuse_option{
    "--misuse", "KIND",
    "the driver commits one protocol misuse on the first line, then runs the --repeat clean lines (docs/misuse.md): "
    "reset-mid-line, start-while-busy, load-while-busy, start-without-load (a second Start with no load; 2^K strobes "
    "from the wrapped counter 14), clock-stopped, load-held-low, overlapping-writes"};
const IntegerOption stop_cycles_option{"--stop-cycles",
                                       "K",
                                       "clock-stopped: periods clock 32 stays stopped",
                                       tb::min_stop_cycles,
                                       tb::max_stop_cycles,
                                       tb::default_stop_cycles};
const TextOption delay_option{"--delay", "TYPE=TIME[,...]",
                              "override one block type: gate, flip-flop, counter, register, mux, multiplier, adder; "
                              "TIME like 10ns, 2.5ns, 800ps (bare number: ns)"};
const TextOption timing_limits_option{
    "--timing-limits", "K=TIME[,...]",
    "timing checks: setup, hold (window around every write / count / strobe edge), pulse (narrower pulses on 34-37 "
    "are glitches); default 0 with zero delays (same-instant races only), else 20/5/20 ns"};
}  // namespace

const IntegerOption repeat_option{"--repeat",
                                  "K",
                                  "run the line K times back to back, no reset between (at most " +
                                      std::to_string(tb::max_recorded_normals) +
                                      " normals per run, a line counting 16 more)",
                                  1,
                                  tb::max_recorded_normals,
                                  1,
                                  "",
                                  "",
                                  Checked::by_request};
const IntegerOption misuse_after_option{"--misuse-after",
                                        "S",
                                        "commit it after S strobes of the line (below the strobes; else after 0)",
                                        0,
                                        tb::max_recorded_normals,
                                        tb::default_misuse_after,
                                        "",
                                        "",
                                        Checked::by_request};
const IntegerOption reset_after_option{"--reset-after",
                                       "S",
                                       "the same as --misuse reset-mid-line --misuse-after S",
                                       0,
                                       tb::max_recorded_normals,
                                       std::nullopt,
                                       "",
                                       "",
                                       Checked::by_request};
const TextOption gtkw_view_option{
    "--gtkw-view", "first-line|whole",
    "what FILE.gtkw opens on: the first line's loads, Start and first strobes, markers at "
    "Start and 35's fall, or the whole run",
    "first-line"};
const TextOption delays_option{"--delays", "zero|typical",
                               "block propagation delays: zero (cycle view) or the typical 74LS figures of "
                               "docs/timing.md (gate 10, flip-flop 25, counter 16, register 21, mux 15, multiplier "
                               "100, adder 58 ns at W=16)",
                               "zero"};
const TextOption model_option{"--model", "pin|tlm|rtl",
                              "pin-level model with the Fig. 5 driver, the TLM-2.0 model through its register map "
                              "(docs/tlm.md), or the generated Verilog, Verilated, on the same pins (zero delays; "
                              "cache NORMGEN_RTL_CACHE, docs/rtl.md)",
                              "pin"};

void add_run_options(Command& c, tb::RunOptions& o) {
    add_device_options(c, o.device);
    add_line_options(c, o.line);
    add_setup_options(c, o.setup);
    c.add(clock_ns_option, o.clock_ns);
    c.add(repeat_option, o.repeat);
    c.add(lines_option, o.lines);
    c.add(vcd_option, o.vcd);
    c.add(gtkw_view_option, o.gtkw_view);
    c.add(csv_option, o.csv);
    add_report_options(c, o.report);
    c.group("Protocol misuse");
    c.add(misuse_option, o.misuse);
    c.add(misuse_after_option, o.misuse_after);
    c.add(stop_cycles_option, o.stop_cycles);
    c.add(reset_after_option, o.reset_after);
    c.group("Delays and timing checks");
    c.add(delays_option, o.delays);
    c.add(delay_option, o.delay);
    c.add(timing_limits_option, o.timing_limits);
    c.group("Model");
    c.add(model_option, o.model);
    c.add(quantum_ns_option, o.quantum_ns);
    c.group("Options");
    c.add(coverage_option, o.coverage);
}

}  // namespace normgen::cli
