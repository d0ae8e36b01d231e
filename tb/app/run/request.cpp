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
// whole ns; else 100 ns.
double run_clock_ns(const OptionValues& o, int width) {
    if (o.has("--clock-ns")) return parse_clock_ns(o);
    const pin::DelayProfile delays = delays_from_text(o.text("--delays", "zero"), o.value("--delay"), width);
    if (delays.is_zero()) return parse_clock_ns(o);
    return minimum_clock_ns(delays, limits_from_text(delays, o.value("--timing-limits")));
}

// --model, and the options it excludes (in the order they are checked).
Model parse_model(const OptionValues& o) {
    const std::string name = o.text("--model", "pin");
    const std::optional<Model> m = model_named(name);
    if (!m) throw InputError("--model must be pin, tlm or rtl, got '" + name + "'");
    if (*m != Model::tlm && o.has("--quantum-ns")) throw InputError("--quantum-ns applies to --model tlm only");
    if (!takes_delays(*m))
        for (const char* option : {"--delay", "--delays", "--timing-limits"})
            if (o.has(option))
                throw InputError(std::string(option) + " applies to --model pin only (" + why_no_delays(*m) + ")");
    if (!has_pins(*m)) {
        if (o.has("--vcd"))
            throw InputError(std::string("--vcd applies to --model pin only (") + why_no_delays(*m) + ")");
        if (o.has("--misuse"))
            throw InputError(
                "--misuse applies to --model pin only (the TLM model has no pins); --reset-after works on both");
    }
    return *m;
}

RunFiles parse_files(const OptionValues& o) {
    RunFiles files;
    if (o.has("--csv")) files.csv = NamedFile{*o.value("--csv"), "--csv"};
    if (o.has("--vcd")) files.vcd = NamedFile{*o.value("--vcd"), "--vcd"};
    if (o.has("--gtkw-view")) {
        const std::string view = *o.value("--gtkw-view");
        if (view != "first-line" && view != "whole")
            throw InputError("--gtkw-view must be first-line or whole, got '" + view + "'");
        if (!files.vcd) throw InputError("--gtkw-view applies with --vcd (it shapes the session FILE.gtkw)");
        if (view == "whole") files.gtkw_view = report::GtkwView::whole;
    }
    return files;
}
}  // namespace

RunRequest run_request(const OptionValues& o) {
    RunRequest r;
    TestbenchOptions& bench = r.bench;
    bench.config = parse_device_config(o);
    const LineRequest line = parse_line(o, bench.config);
    bench.clock_period = sc_core::sc_time(run_clock_ns(o, bench.config.arith.width), sc_core::SC_NS);
    const long long strobes = bench.config.variant.strobes_per_line(line.pixels);
    if (o.has("--lines") && !lines_from_file(o))
        throw InputError("--lines takes a FILE of lines; a repeat count is --repeat " + *o.value("--lines") +
                         " (write ./" + *o.value("--lines") + " for a file of that name)");
    const bool file = lines_from_file(o);
    for (const char* option : {"--misuse", "--reset-after", "--repeat"})
        if (file && o.has(option))
            throw InputError(std::string(option) + " applies to one line (--na/--nb), not to --lines FILE");
    const long long reset_after =
        o.integer("--reset-after", -1, 0, strobes - 1, "the line has " + std::to_string(strobes) + " strobes");
    // A line's record weighs about as much as 16 normals (docs/performance.md).
    const long long line_cost = line.pixels + 16;
    const long long repeats =
        file ? 1
             : o.integer(
                   "--repeat", 1, 1, std::max(1LL, max_recorded_normals / line_cost - (reset_after >= 0)),
                   "at most " + std::to_string(max_recorded_normals) + " normals per run, a line counting 16 more");
    report::RunReportLayout& layout = r.layout;
    layout.rows = static_cast<std::size_t>(o.integer("--rows", 40, 0, 1LL << 40));
    layout.line_table = file;
    layout.target_shade8 = o.real("--target-shade8", 0.5, 0, 255, Lower::open);
    layout.pixels = line.pixels;
    const std::vector<ref::LineSetup> setups = parse_line_setups(o, bench.config, line);
    r.model = parse_model(o);
    const MisuseRequest ask{o.value("--misuse"), o.value("--misuse-after"), o.value("--stop-cycles"),
                            o.value("--reset-after")};
    MisusePlan plan = plan_misuse(ask, LineJob{setups.front(), strobes}, repeats, bench.config, max_recorded_normals);
    if (file) {
        plan.jobs.clear();
        for (const ref::LineSetup& s : setups) plan.jobs.push_back({s, strobes});
    }
    r.jobs = std::move(plan.jobs);
    r.misused_line = plan.misused_line;
    r.show_line_after_misuse = reset_after >= 0;
    if (!has_pins(r.model)) {
        if (o.has("--quantum-ns")) r.quantum = parse_quantum(o);
    } else {
        bench.model = r.model == Model::rtl ? DeviceModel::rtl : DeviceModel::pin;
        bench.delays = delays_from_text(o.text("--delays", "zero"), o.value("--delay"), bench.config.arith.width);
        bench.timing_checks = limits_from_text(bench.delays, o.value("--timing-limits"));
        if (!bench.delays.is_zero()) bench.timing = driver_timing_for_74ls();
    }
    r.files = parse_files(o);
    return r;
}

}  // namespace normgen::tb
