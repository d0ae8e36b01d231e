// The TLM run's own scoreboard: TlmBench checks the bus, this checks each line's strobed codes
// against the reference arithmetic and counts, as the pin-level scoreboard does.
#include <normgen/ref/input_error.hpp>
#include <normgen/tlm/register_map.hpp>
#include "app/run/model.hpp"
#include "tlm/tlm_bench.hpp"

namespace normgen::tb {

using sc_core::sc_time;

namespace {
constexpr std::uint32_t error_bits = tlm_model::status_bits::fifo_overflow | tlm_model::status_bits::fifo_underflow |
                                     tlm_model::status_bits::start_refused | tlm_model::status_bits::config_error |
                                     tlm_model::status_bits::timeout;

// RESET when the LineDriver would: a quarter period after the S-th strobe (after 35 rises for S = 0).
sc_time reset_offset(const RunRequest& r, const LineJob& job, const tlm_model::SequenceTiming& timing) {
    const tlm_model::ClockTimeline clock(r.bench.clock_period);
    const tlm_model::LineTimes l = tlm_model::line_times(
        sc_core::SC_ZERO_TIME, timing, r.bench.config.variant.start_edge, clock, job.setup.counter + 1);
    const sc_time at = (job.after_strobes == 0 ? l.busy_rise : l.strobe(job.after_strobes - 1)) + clock.cycle() / 4;
    const sc_time start_done = tlm_model::start_command_duration(timing);
    return at > start_done ? at - start_done : sc_core::SC_ZERO_TIME;
}

// The strobed codes of one line with the reference's ideals and flags beside them.
std::vector<ref::ReferenceNormal> as_strobes(const TlmLineOutcome& line,
                                             const std::vector<ref::ReferenceNormal>& reference) {
    std::vector<ref::ReferenceNormal> strobes;
    for (std::size_t k = 0; k < line.normals.size(); ++k) {
        ref::ReferenceNormal n = k < reference.size() ? reference[k] : ref::ReferenceNormal{};
        n.t = line.normals[k].entry.t;
        n.code = line.normals[k].entry.code;
        strobes.push_back(n);
    }
    return strobes;
}

void add_lines(TlmBench& bench, const RunRequest& r, const tlm_model::SequenceTiming& timing) {
    for (const LineJob& job : r.jobs) {
        if (job.misuse == Misuse::none) bench.add_line({job.setup, {}, {}, {}, {}});
        else if (job.misuse == Misuse::reset_mid_line)
            bench.add_line({job.setup, {}, {}, reset_offset(r, job, timing), {}});
        else throw InputError("the TLM model has no pins: it takes a reset mid-line, not another protocol misuse");
    }
}
}  // namespace

report::RunOutcome run_tlm(const RunRequest& r) {
    TlmBenchOptions options;
    options.config = r.bench.config;
    options.clock_period = r.bench.clock_period;
    options.quantum = r.quantum;
    TlmBench bench("tb", options, {TlmTarget::tlm_model});
    add_lines(bench, r, options.timing);
    const bool finished = bench.run();
    const LineInitiator& initiator = bench.initiator(0);
    report::RunOutcome outcome;
    outcome.errors = initiator.bus_errors() + (finished ? 0 : 1);
    if (!finished) SC_REPORT_ERROR("normgen/tlm-run", "simulation time budget spent before the initiator finished");

    report::TlmFindings t;
    t.lines = static_cast<long long>(initiator.outcomes().size());
    t.expected_per_line = r.jobs.front().expected_strobes;  // every line has the same pixels
    std::vector<const LineJob*> clean;  // the lines read in full, in order
    for (const LineJob& job : r.jobs)
        if (job.misuse == Misuse::none) clean.push_back(&job);
    std::size_t next = 0;
    const TlmLineOutcome* shown = nullptr;
    for (const auto& line : initiator.outcomes()) {
        if (line.status & error_bits) ++outcome.errors;
        if (line.reset) continue;
        if (!shown) shown = &line;
        const LineJob& job = *clean[std::min(next++, clean.size() - 1)];
        const long long expected = job.expected_strobes;
        const auto reference = ref::reference_line(job.setup, r.bench.config.arith, expected);
        outcome.records.push_back(ref::make_record("tlm", r.bench.config, job.setup, as_strobes(line, reference)));
        t.normals += static_cast<long long>(line.normals.size());
        if (static_cast<long long>(line.normals.size()) != expected || line.strobes != line.normals.size())
            ++t.wrong_counts;
        for (std::size_t k = 0; k < line.normals.size() && k < reference.size(); ++k)
            if (line.normals[k].entry.code != reference[k].code || line.normals[k].entry.t != reference[k].t)
                ++t.mismatches;
    }
    outcome.errors += t.mismatches + t.wrong_counts;
    if (shown) {
        outcome.shown = 0;
        t.start_to_done = shown->done_time - shown->start_time;
        if (!shown->normals.empty()) t.start_to_first_strobe = shown->normals.front().time - shown->start_time;
        if (shown->normals.size() > 1) t.strobe_period = shown->normals[1].time - shown->normals[0].time;
    }
    outcome.end_time = sc_core::sc_time_stamp();
    outcome.clock_period = options.clock_period;
    outcome.tlm = t;
    return outcome;
}

}  // namespace normgen::tb
