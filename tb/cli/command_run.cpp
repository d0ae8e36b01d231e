// `normgen run`: one line (or several back to back) through the pin-level model with the
// Fig. 5 driver, the scoreboard and the handshake checker.
#include <sys/stat.h>

#include <algorithm>
#include <iostream>
#include <memory>
#include <optional>

#include "commands.hpp"
#include "csv_writer.hpp"
#include "delay_options.hpp"
#include "device_options.hpp"
#include "gtkw_writer.hpp"
#include "input_error.hpp"
#include "literal_notes.hpp"
#include "misuse_options.hpp"
#include "output_set.hpp"
#include "run_tlm.hpp"
#include "testbench.hpp"
#include "text_report.hpp"
#include "timing_report.hpp"
#include "vcd_capture.hpp"

namespace normgen::cli {

namespace {
const char* const help =
    "usage: normgen run [options]\n"
    "Runs the pin-level model of UA 18419 U through the Fig. 5 sequence and checks every normal\n"
    "bit-exactly against the reference arithmetic and the 34/35 handshake.\n"
    "Exit status: 0 every check held, 1 a scoreboard or protocol check failed, 2 bad input,\n"
    "3 internal error.\n\n";

void print_handshake(std::ostream& out, const tb::HandshakeChecker& checker, const Variant& v, long long pixels) {
    const auto& f = checker.figures();
    out << "handshake: strobes per line";
    for (long long s : f.strobes_per_line) out << ' ' << s;
    out << " (counter loaded with " << v.counter_value(pixels) << "; " << v.strobes_per_line(pixels)
        << " expected, intended n-2 = " << pixels - 2 << ")\n"
        << "  Start -> 35 rises: " << f.start_to_busy.to_string() << "\n"
        << "  strobe period on 34: " << f.strobe_period.to_string() << ", width: " << f.strobe_width.to_string()
        << "\n  last strobe -> 35 falls: " << f.last_strobe_to_idle.to_string() << '\n';
}

// --vcd X writes the regular files X.vcd and X.gtkw beside X; X itself must not be a device.
output::AtomicFile& add_vcd_file(output::OutputSet& outputs, const std::string& given, const std::string& path) {
    const auto not_regular = [](const std::string& name) {
        return InputError("--vcd: '" + name + "' is not a regular file (--vcd X writes the files X.vcd and X.gtkw)");
    };
    if (given.empty()) throw InputError("--vcd needs a file name, got ''");
    struct stat s {};
    if (stat(given.c_str(), &s) == 0 && S_ISDIR(s.st_mode))
        throw InputError("--vcd: '" + given + "' is a directory, not a file name");
    if (stat(given.c_str(), &s) == 0 && !S_ISREG(s.st_mode)) throw not_regular(given);
    if (stat(path.c_str(), &s) == 0 && !S_ISREG(s.st_mode) && !S_ISDIR(s.st_mode)) throw not_regular(path);
    return outputs.add(path, "--vcd");
}
}  // namespace

int command_run(const Args& args) {
    const Options o(args,
                    merge({device_value_options, line_value_options, delay_value_options, model_value_options,
                           misuse_value_options, {"--clock-ns", "--vcd", "--csv", "--rows", "--lines"}}),
                    {"--help"});
    if (o.flag("--help")) {
        std::cout << help << device_options_help << line_options_help
                  << "  --clock-ns P                 period of clock 32 in ns, a multiple of 0.002 (default 100; with\n"
                     "                               --delays/--delay, the shortest period their paths allow)\n"
                     "  --lines K                    run the line K times back to back, no reset between (default 1;\n"
                     "                               at most 4194304 normals per run, a line counting 16 more)\n"
                     "  --lines FILE                 instead of --na/--nb: every line of FILE back to back, one row\n"
                     "                               'ax,ay,az bx,by,bz' each (# comments), of --pixels pixels; a value\n"
                     "                               of digits only is K (write ./K for a file named K)\n"
                     "  --vcd FILE                   VCD of every pin, net and block output (timescale 1 ps),\n"
                     "                               and FILE.gtkw, a GTKWave session: gtkwave FILE.vcd FILE.gtkw\n"
                     "  --csv FILE                   per-pixel CSV of the first line (docs/csv-format.md)\n"
                     "  --rows R                     rows printed, 0 for none (default 40)\n"
                  << misuse_options_help << delay_options_help << model_options_help;
        return 0;
    }
    const DeviceConfig config = parse_device_config(o);
    const LineRequest line = parse_line(o, config);
    const double clock_ns = run_clock_ns(o, config.arith.width);
    const long long strobes = config.variant.strobes_per_line(line.pixels);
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
    const auto rows = static_cast<std::size_t>(o.integer("--rows", 40, 0, 1LL << 40));
    const std::vector<ref::LineSetup> setups = parse_line_setups(o, config);
    const ref::LineSetup& setup = setups.front();
    const Model model = parse_model(o);
    if (model == Model::tlm && o.has("--misuse"))
        throw InputError("--misuse applies to --model pin only (the TLM model has no pins); --reset-after works on both");
    MisusePlan plan = plan_misuse(o, tb::LineJob{setup, strobes}, repeats, config);
    if (file) {
        plan.jobs.clear();
        for (const ref::LineSetup& s : setups) plan.jobs.push_back({s, strobes});
    }
    // Every output is checked and its temporary created before the simulation starts.
    output::OutputSet outputs;
    output::AtomicFile* csv = o.has("--csv") ? &outputs.add(*o.value("--csv"), "--csv") : nullptr;
    if (model == Model::tlm) {
        const std::vector<ref::LineSetup> sequence = file ? setups : std::vector<ref::LineSetup>(static_cast<std::size_t>(repeats), setup);
        return run_tlm(o, {config, sequence, clock_ns, reset_after, rows, file}, csv);
    }

    tb::TestbenchOptions options;
    options.config = config;
    options.model = model == Model::rtl ? tb::DeviceModel::rtl : tb::DeviceModel::pin;
    options.clock_period = sc_core::sc_time(clock_ns, sc_core::SC_NS);
    apply_delay_options(o, config.arith.width, options);
    // Rows only for the line shown below (and the one after a reset); every other line summarised.
    const long long shown_first = std::max(0LL, static_cast<long long>(plan.misused_line));
    options.keep_rows = [shown_first, after = reset_after >= 0](long long k) {
        return k == shown_first || (after && k == shown_first + 1);
    };
    std::optional<output::VcdCapture> vcd;  // outlives the bench: its tracer writes into it
    output::AtomicFile* gtkw = nullptr;     // written after the run: the session zooms to its length
    if (auto path = o.value("--vcd")) {
        output::AtomicFile& file = add_vcd_file(outputs, *path, report::vcd_path_for(*path));
        gtkw = &add_vcd_file(outputs, *path, report::gtkw_path_for(*path));
        vcd.emplace(file);
        options.vcd_path = vcd->tracer_path();
    }
    auto bench = std::make_unique<tb::Testbench>("tb", options);
    for (const tb::LineJob& job : plan.jobs) bench->add_line(job);

    print_literal_notes(std::cout, config);
    print_delays(std::cout, options.delays);
    const tb::RunResult result = bench->run();

    const auto& sb = bench->scoreboard();
    const auto& records = sb.records();
    // A line cut short by reset shows the clean line after it; any other misuse shows itself.
    std::size_t shown = plan.misused_line < 0 ? 0 : static_cast<std::size_t>(plan.misused_line);
    if (reset_after >= 0 && records.size() > shown + 1) ++shown;
    if (shown < records.size()) {
        report::print_setup(std::cout, records[shown]);
        if (rows > 0) report::print_normals(std::cout, records[shown], rows);
        report::print_accuracy(std::cout, records[shown]);
    }
    if (file) report::print_line_table(std::cout, records);
    print_handshake(std::cout, bench->checker(), config.variant, line.pixels);
    print_timing(std::cout, *bench->timing_checker());
    const auto& s = sb.summary();
    std::cout << "scoreboard: " << s.lines << " line(s), " << s.normals << " normals, " << s.mismatches
              << " mismatches against the reference; wraps: " << s.result_overflows << " wrong components, "
              << s.product_overflows << " products, " << s.adder_overflows << " sums";
    if (s.first_overflow_t) std::cout << ", first at pixel t=" << *s.first_overflow_t << " (" << s.first_overflow_blocks << ")";
    std::cout << "\n"
              << "simulated " << result.end_time.to_string() << " at a clock period of " << options.clock_period.to_string()
              << "\nresult: " << (result.errors == 0 ? "PASS" : "FAIL") << " (" << result.errors << " error(s))\n";
    if (csv && shown < records.size()) {
        report::write_line_csv(csv->stream(), records[shown], {{"clock_ns", std::to_string(clock_ns)}});
    } else if (csv) {
        std::cout << "no line was recorded: no CSV written\n";
        outputs.discard(*csv);
    }
    bench.reset();  // closes the tracer
    if (vcd) vcd->finish();
    if (gtkw) gtkw->stream() << report::gtkw_session(*o.value("--vcd"), config, 
                                        static_cast<std::uint64_t>(result.end_time / sc_core::sc_time(1, sc_core::SC_PS)));
    outputs.commit();
    return result.errors == 0 ? 0 : 1;
}

}  // namespace normgen::cli
