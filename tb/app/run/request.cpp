#include "app/run/request.hpp"

#include <algorithm>

#include "app/common/device_request.hpp"
#include <normgen/ref/input_error.hpp>
#include "app/run/misuse_plan.hpp"
#include "app/run/delays.hpp"
#include "app/common/clock_request.hpp"

namespace normgen::tb {

namespace {
// The clock of `run`: --clock-ns if given; with non-zero delays and no --clock-ns, the shortest
// period the device's clocked paths allow (tb::clocked_paths, docs/timing.md), rounded up to
// whole ns; else the default.
double run_clock_ns(const RunOptions& o, int width) {
    if (o.clock_ns) return clock_ns(o.clock_ns);
    const pin::DelayProfile delays = delays_from_text(cli::delays_option.read(o.delays), o.delay, width);
    if (delays.is_zero()) return clock_ns(o.clock_ns);
    return minimum_clock_ns(delays, limits_from_text(delays, o.timing_limits));
}

// --model, and the options it excludes (in the order they are checked).
Model parse_model(const RunOptions& o) {
    const std::string name = cli::model_option.read(o.model);
    const std::optional<Model> m = model_named(name);
    if (!m) throw InputError("--model must be pin, tlm or rtl, got '" + name + "'");
    if (*m != Model::tlm && o.quantum_ns) throw InputError("--quantum-ns applies to --model tlm only");
    if (!takes_delays(*m))
        for (const auto& [given, option] : {std::pair{&o.delay, "--delay"}, std::pair{&o.delays, "--delays"},
                                            std::pair{&o.timing_limits, "--timing-limits"}})
            if (*given)
                throw InputError(std::string(option) + " applies to --model pin only (" + why_no_delays(*m) + ")");
    if (!has_pins(*m)) {
        if (o.vcd) throw InputError(std::string("--vcd applies to --model pin only (") + why_no_delays(*m) + ")");
        if (o.misuse)
            throw InputError(
                "--misuse applies to --model pin only (the TLM model has no pins); --reset-after works on both");
    }
    return *m;
}

RunFiles parse_files(const RunOptions& o) {
    RunFiles files;
    if (o.csv) files.csv = NamedFile{*o.csv, "--csv"};
    if (o.vcd) files.vcd = NamedFile{*o.vcd, "--vcd"};
    const std::string view = cli::gtkw_view_option.read(o.gtkw_view);
    if (view != "first-line" && view != "whole")
        throw InputError("--gtkw-view must be first-line or whole, got '" + view + "'");
    if (o.gtkw_view && !files.vcd) throw InputError("--gtkw-view applies with --vcd (it shapes the session FILE.gtkw)");
    files.gtkw_view = view == "whole" ? report::GtkwView::whole : report::GtkwView::first_line;
    return files;
}
}  // namespace

RunRequest run_request(const RunOptions& o) {
    RunRequest r;
    TestbenchOptions& bench = r.bench;
    bench.config = device_config(o.device);
    const LineRequest line = line_request(o.line, bench.config);
    bench.clock_period = sc_core::sc_time(run_clock_ns(o, bench.config.arith.width), sc_core::SC_NS);
    const long long strobes = bench.config.variant.strobes_per_line(line.pixels);
    const bool file = lines_from_file(o.lines);
    if (o.lines && !file)
        throw InputError("--lines takes a FILE of lines; a repeat count is --repeat " + *o.lines + " (write ./" +
                         *o.lines + " for a file of that name)");
    for (const auto& [given, option] :
         {std::pair{o.misuse.has_value(), "--misuse"}, std::pair{o.reset_after.has_value(), "--reset-after"},
          std::pair{o.repeat.has_value(), "--repeat"}})
        if (file && given)
            throw InputError(std::string(option) + " applies to one line (--na/--nb), not to --lines FILE");
    const long long reset_after = cli::reset_after_option.read(o.reset_after, 0, strobes - 1, -1,
                                                               "the line has " + std::to_string(strobes) + " strobes");
    // A line's record weighs about as much as 16 normals (docs/performance.md).
    const long long line_cost = line.pixels + 16;
    const long long repeats =
        file ? 1
             : cli::repeat_option.read(
                   o.repeat, std::max(1LL, max_recorded_normals / line_cost - (reset_after >= 0)),
                   "at most " + std::to_string(max_recorded_normals) + " normals per run, a line counting 16 more");
    report::RunReportLayout& layout = r.layout;
    layout.rows = static_cast<std::size_t>(cli::rows_option.read(o.report.rows));
    layout.line_table = file;
    layout.target_shade8 = cli::target_shade8_option.read(o.report.target_shade8);
    layout.target_option = cli::target_shade8_option.name;
    layout.widths_command = cli::widths_command;
    layout.pixels = line.pixels;
    const std::vector<ref::LineSetup> setups = line_setups(o.line, o.setup, o.lines, bench.config, line);
    r.model = parse_model(o);
    const MisuseRequest ask{o.misuse, o.misuse_after, o.stop_cycles, o.reset_after};
    MisusePlan plan = plan_misuse(ask, LineJob{setups.front(), strobes}, repeats, bench.config, max_recorded_normals);
    if (file) {
        plan.jobs.clear();
        for (const ref::LineSetup& s : setups) plan.jobs.push_back({s, strobes});
    }
    r.jobs = std::move(plan.jobs);
    r.misused_line = plan.misused_line;
    r.show_line_after_misuse = reset_after >= 0;
    if (!has_pins(r.model)) {
        if (o.quantum_ns) r.quantum = quantum(*o.quantum_ns);
    } else {
        bench.model = r.model;
        bench.delays = delays_from_text(cli::delays_option.read(o.delays), o.delay, bench.config.arith.width);
        bench.timing_checks = limits_from_text(bench.delays, o.timing_limits);
        if (!bench.delays.is_zero()) bench.timing = driver_timing_for_74ls();
    }
    r.files = parse_files(o);
    return r;
}

}  // namespace normgen::tb
