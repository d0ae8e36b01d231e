#include "compare_session.hpp"

#include "outcome_compare.hpp"

namespace normgen::tb {

int compare_session(const CompareJob& job, std::ostream& out) {
    const TlmBenchOptions& options = job.bench;
    TlmBench bench("compare", options, {TlmTarget::tlm_model, TlmTarget::pin_transactor});
    for (const auto& line : random_tlm_lines(options.config, job.lines, options.clock_period, options.timing))
        bench.add_line(line);
    const bool finished = bench.run();
    const OutcomeComparison c = compare_outcomes(bench.initiator(0).outcomes(), bench.initiator(1).outcomes(), job.shown);
    for (const auto& s : c.shown) out << "difference: " << s << '\n';
    const long long bus_errors = bench.initiator(0).bus_errors() + bench.initiator(1).bus_errors();
    out << "compare: " << c.lines << " line(s), " << c.normals << " normals, " << c.differences << " difference(s), "
        << bus_errors << " bus error(s); simulated " << sc_core::sc_time_stamp().to_string() << " at a clock period of "
        << options.clock_period.to_string() << '\n';
    const bool same = finished && c.differences == 0 && bus_errors == 0;
    if (!finished) out << "the simulation time budget ran out before both initiators finished\n";
    out << "result: " << (same ? "IDENTICAL" : "DIFFERENT") << '\n';
    return same ? 0 : 1;
}

}  // namespace normgen::tb
