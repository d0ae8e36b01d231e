// `normgen run`: one line (or several back to back) through the pin-level model (or the Verilated
// device in its slot) with the Fig. 5 driver and every checker, or through the TLM model
// (tb::run_session).
#include <algorithm>
#include <iostream>

#include "commands.hpp"
#include "delay_options.hpp"
#include "device_options.hpp"
#include "input_error.hpp"
#include "misuse_options.hpp"
#include "run_session.hpp"
#include "thin_cli.hpp"

namespace normgen::cli {

namespace {
void add_options(CommandLine& c) {
    add_device_options(c);
    add_line_options(c);
    c.value("--clock-ns", "P",
            "period of clock 32 in ns, a multiple of 0.002 (default 100; with --delays/--delay, the shortest period "
            "their paths allow)");
    c.value("--lines", "K|FILE",
            "K: run the line K times back to back, no reset between (default 1; at most 4194304 normals per run, a "
            "line counting 16 more). FILE: instead of --na/--nb, every line of FILE back to back, one row "
            "'ax,ay,az bx,by,bz' each (# comments), of --pixels pixels; a value of digits only is K (write ./K for a "
            "file named K)");
    c.value("--vcd", "FILE",
            "FILE.vcd: every pin, net and block output (timescale 1 ps), and FILE.gtkw, a GTKWave session: "
            "gtkwave FILE.vcd FILE.gtkw");
    c.value("--csv", "FILE", "per-pixel CSV of the first line (docs/csv-format.md)");
    c.value("--rows", "R", "rows printed, 0 for none (default 40)");
    c.flag("--quiet", "no report on standard output, no 'wrote FILE' lines; errors and the exit code stay");
    add_misuse_options(c);
    add_delay_options(c);
    const char* const group = "Model";
    c.value("--model", "pin|tlm|rtl",
            "pin-level model with the Fig. 5 driver (default), the TLM-2.0 model through its register map "
            "(docs/tlm.md), or the generated Verilog, Verilated, on the same pins (zero delays; cache "
            "NORMGEN_RTL_CACHE, docs/rtl.md)", group);
    c.value("--quantum-ns", "Q", "--model tlm: run the initiator decoupled with this global quantum", group);
}

tb::RunModel parse_model(const CommandLine& o) {
    const std::string m = o.text("--model", "pin");
    if (m == "tlm") {
        for (const char* name : {"--delay", "--delays", "--timing-limits", "--vcd"})
            if (o.has(name)) throw InputError(std::string(name) + " applies to --model pin only (the TLM model has no pins or delays)");
        if (o.has("--misuse"))
            throw InputError("--misuse applies to --model pin only (the TLM model has no pins); --reset-after works on both");
        return tb::RunModel::tlm;
    }
    if (m != "pin" && m != "rtl") throw InputError("--model must be pin, tlm or rtl, got '" + m + "'");
    if (o.has("--quantum-ns")) throw InputError("--quantum-ns applies to --model tlm only");
    if (m == "pin") return tb::RunModel::pin;
    for (const char* name : {"--delay", "--delays", "--timing-limits"})
        if (o.has(name)) throw InputError(std::string(name) + " applies to --model pin only (the rtl device has zero delays)");
    return tb::RunModel::rtl;
}

tb::RunRequest parse_request(const CommandLine& o, report::RunReportLayout& layout) {
    tb::RunRequest r;
    r.config = parse_device_config(o);
    const LineRequest line = parse_line(o, r.config);
    r.clock_ns = run_clock_ns(o, r.config.arith.width);
    const long long strobes = r.config.variant.strobes_per_line(line.pixels);
    const bool file = lines_from_file(o);
    for (const char* option : {"--misuse", "--reset-after"})
        if (file && o.has(option)) throw InputError(std::string(option) + " applies to one line (--na/--nb), not to --lines FILE");
    const long long reset_after =
        o.integer("--reset-after", -1, 0, strobes - 1, "the line has " + std::to_string(strobes) + " strobes");
    // A line's record weighs about as much as 16 normals (measured: 2.7 kB a line of 3 pixels).
    const long long line_cost = line.pixels + 16;
    const long long repeats =
        file ? 1
             : o.integer("--lines", 1, 1, std::max(1LL, max_recorded_normals / line_cost - (reset_after >= 0)),
                         "at most " + std::to_string(max_recorded_normals) + " normals per run, a line counting 16 more");
    layout.rows = static_cast<std::size_t>(o.integer("--rows", 40, 0, 1LL << 40));
    layout.line_table = file;
    layout.pixels = line.pixels;
    const std::vector<ref::LineSetup> setups = parse_line_setups(o, r.config);
    r.model = parse_model(o);
    tb::MisusePlan plan = plan_misuse(o, tb::LineJob{setups.front(), strobes}, repeats, r.config);
    if (file) {
        plan.jobs.clear();
        for (const ref::LineSetup& s : setups) plan.jobs.push_back({s, strobes});
    }
    r.jobs = std::move(plan.jobs);
    r.misused_line = plan.misused_line;
    r.show_line_after_misuse = reset_after >= 0;
    if (r.model == tb::RunModel::tlm) {
        if (o.has("--quantum-ns")) r.quantum = parse_quantum(o);
    } else {
        apply_delay_options(o, r.config.arith.width, r);
    }
    return r;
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
    report::RunReportLayout layout;
    const tb::RunRequest request = parse_request(o, layout);
    tb::RunFiles files;
    if (o.has("--csv")) files.csv = tb::NamedFile{*o.value("--csv"), "--csv"};
    if (o.has("--vcd")) files.vcd = tb::NamedFile{*o.value("--vcd"), "--vcd"};
    return tb::run_session(request, files, layout, report_out(o.flag("--quiet")));
}

}  // namespace normgen::cli
