#include <algorithm>
#include <memory>
#include <stdexcept>
#include <string>

#include <normgen/rtl/verilated_library.hpp>
#include "app/run/model.hpp"
#include "sim/testbench.hpp"

namespace normgen::tb {

namespace {
report::TimingFindings findings_of(const TimingChecker& c) {
    return {c.limits(), c.record().checked_edges, c.record().ready_to_load, c.errors(), c.paths(),
            c.op10(),   c.watches_registers()};
}
}  // namespace

report::RunOutcome run_pin(const RunRequest& r, std::ostream* vcd) try {
    TestbenchOptions options = r.bench;
    options.vcd_stream = vcd;
    // A line cut short by reset shows the clean line after it; any other misuse shows itself.
    const long long first = std::max(0, r.misused_line);
    const bool after = r.show_line_after_misuse;
    // Rows only for the line shown (and the one after a reset); every other line summarised.
    options.keep_rows = [first, after](long long k) { return k == first || (after && k == first + 1); };
    Testbench bench("tb", options);
    for (const LineJob& job : r.jobs) bench.add_line(job);
    const RunResult result = bench.run();

    report::RunOutcome outcome;
    outcome.errors = result.errors;
    outcome.records = bench.take_records();
    const auto shown =
        static_cast<std::size_t>(first) + (after && outcome.records.size() > static_cast<std::size_t>(first) + 1);
    if (shown < outcome.records.size()) outcome.shown = shown;
    outcome.end_time = result.end_time;
    outcome.clock_period = options.clock_period;
    outcome.pin = report::PinFindings{bench.checker().figures(), {}, bench.scoreboard().summary()};
    if (const TimingChecker* timing = bench.timing_checker()) outcome.pin->timing = findings_of(*timing);
    return outcome;
} catch (const rtl::LibraryError& e) {  // the Verilated device of --model rtl: not built or loaded
    throw std::runtime_error("--model rtl: " + std::string(e.what()));
}

}  // namespace normgen::tb
