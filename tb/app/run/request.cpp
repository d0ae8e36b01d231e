#include "app/run/request.hpp"

#include <algorithm>

#include "app/common/device_request.hpp"
#include <normgen/ref/input_error.hpp>
#include "app/run/misuse_plan.hpp"
#include "app/run/delays.hpp"
#include "app/common/clock_request.hpp"

namespace normgen::tb {

namespace {
// The run's delays and timing-check limits.
void apply_delay_options(const OptionValues& o, int width, RunRequest& run) {
    run.delays = delays_from_text(o.text("--delays", "zero"), o.value("--delay"), width);
    run.timing_limits = limits_from_text(run.delays, o.value("--timing-limits"));
}

// The clock of `run`: --clock-ns if given; with non-zero delays and no --clock-ns, the shortest
// period the device's clocked paths allow (tb::clocked_paths, docs/timing.md), rounded up to
// whole ns; else 100 ns.
double run_clock_ns(const OptionValues& o, int width) {
    if (o.has("--clock-ns")) return parse_clock_ns(o);
    const pin::DelayProfile delays = delays_from_text(o.text("--delays", "zero"), o.value("--delay"), width);
    if (delays.is_zero()) return parse_clock_ns(o);
    return minimum_clock_ns(delays, limits_from_text(delays, o.value("--timing-limits")));
}

RunModel parse_model(const OptionValues& o) {
    const std::string m = o.text("--model", "pin");
    if (m == "tlm") {
        for (const char* name : {"--delay", "--delays", "--timing-limits", "--vcd"})
            if (o.has(name)) throw InputError(std::string(name) + " applies to --model pin only (the TLM model has no pins or delays)");
        if (o.has("--misuse"))
            throw InputError("--misuse applies to --model pin only (the TLM model has no pins); --reset-after works on both");
        return RunModel::tlm;
    }
    if (m != "pin" && m != "rtl") throw InputError("--model must be pin, tlm or rtl, got '" + m + "'");
    if (o.has("--quantum-ns")) throw InputError("--quantum-ns applies to --model tlm only");
    if (m == "pin") return RunModel::pin;
    for (const char* name : {"--delay", "--delays", "--timing-limits"})
        if (o.has(name)) throw InputError(std::string(name) + " applies to --model pin only (the rtl device has zero delays)");
    return RunModel::rtl;
}

RunRequest parse_request(const OptionValues& o, report::RunReportLayout& layout) {
    RunRequest r;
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
    layout.target_shade8 = o.real("--target-shade8", 0.5, 0, 255, Lower::open);
    layout.pixels = line.pixels;
    const std::vector<ref::LineSetup> setups = parse_line_setups(o, r.config);
    r.model = parse_model(o);
    const MisuseAsk ask{o.value("--misuse"), o.value("--misuse-after"), o.value("--stop-cycles"), o.value("--reset-after")};
    MisusePlan plan = plan_misuse(ask, LineJob{setups.front(), strobes}, repeats, r.config, max_recorded_normals);
    if (file) {
        plan.jobs.clear();
        for (const ref::LineSetup& s : setups) plan.jobs.push_back({s, strobes});
    }
    r.jobs = std::move(plan.jobs);
    r.misused_line = plan.misused_line;
    r.show_line_after_misuse = reset_after >= 0;
    if (r.model == RunModel::tlm) {
        if (o.has("--quantum-ns")) r.quantum = parse_quantum(o);
    } else {
        apply_delay_options(o, r.config.arith.width, r);
    }
    return r;
}
}  // namespace

RunCommand run_command(const OptionValues& o) {
    RunCommand c;
    c.request = parse_request(o, c.layout);
    if (o.has("--csv")) c.files.csv = NamedFile{*o.value("--csv"), "--csv"};
    if (o.has("--vcd")) c.files.vcd = NamedFile{*o.value("--vcd"), "--vcd"};
    if (o.has("--gtkw-view")) {
        const std::string view = *o.value("--gtkw-view");
        if (view != "first-line" && view != "whole") throw InputError("--gtkw-view must be first-line or whole, got '" + view + "'");
        if (!c.files.vcd) throw InputError("--gtkw-view applies with --vcd (it shapes the session FILE.gtkw)");
        if (view == "whole") c.files.gtkw_view = report::GtkwView::whole;
    }
    return c;
}

}  // namespace normgen::tb
