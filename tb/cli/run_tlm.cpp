#include "run_tlm.hpp"

#include <iostream>

#include "csv_writer.hpp"
#include "delay_options.hpp"
#include "input_error.hpp"
#include "literal_notes.hpp"
#include "register_map.hpp"
#include "text_report.hpp"
#include "tlm_bench.hpp"

namespace normgen::cli {

using sc_core::sc_time;

const std::set<std::string> model_value_options = {"--model", "--quantum-ns"};
const char* const model_options_help =
    "  --model pin|tlm|rtl          pin-level model with the Fig. 5 driver (default), the TLM-2.0 model\n"
    "                               through its register map (docs/tlm.md), or the generated Verilog,\n"
    "                               Verilated, on the same pins (zero delays; cache NORMGEN_RTL_CACHE,\n"
    "                               docs/rtl.md)\n"
    "  --quantum-ns Q               --model tlm: run the initiator decoupled with this global quantum\n";

Model parse_model(const Options& o) {
    const std::string m = o.text("--model", "pin");
    if (m == "tlm") return Model::tlm;
    if (m != "pin" && m != "rtl") throw InputError("--model must be pin, tlm or rtl, got '" + m + "'");
    if (o.has("--quantum-ns")) throw InputError("--quantum-ns applies to --model tlm only");
    if (m == "rtl")
        for (const auto& name : delay_value_options)
            if (o.has(name)) throw InputError(name + " applies to --model pin only (the rtl device has zero delays)");
    return m == "rtl" ? Model::rtl : Model::pin;
}

namespace {
constexpr std::uint32_t error_bits = tlm_model::status_bits::fifo_overflow | tlm_model::status_bits::fifo_underflow |
                                     tlm_model::status_bits::start_refused | tlm_model::status_bits::config_error |
                                     tlm_model::status_bits::timeout;

void reject_pin_only_options(const Options& o) {
    std::set<std::string> pin_only = delay_value_options;
    pin_only.insert("--vcd");
    for (const auto& name : pin_only)
        if (o.has(name)) throw InputError(name + " applies to --model pin only (the TLM model has no pins or delays)");
}

// RESET when the LineDriver would: a quarter period after the S-th strobe (after 35 rises for S = 0).
sc_time reset_offset(const RunRequest& r, const tlm_model::SequenceTiming& timing, sc_time period) {
    const tlm_model::ClockTimeline clock(period);
    const tlm_model::LineTimes l = tlm_model::line_times(sc_core::SC_ZERO_TIME, timing, r.config.variant.start_edge,
                                                         clock, r.setups.front().counter + 1);
    const sc_time at = (r.reset_after == 0 ? l.busy_rise : l.strobe(r.reset_after - 1)) + clock.cycle() / 4;
    const sc_time start_done = tlm_model::start_command_duration(timing);
    return at > start_done ? at - start_done : sc_core::SC_ZERO_TIME;
}
// The strobed codes of one line with the reference's ideals and flags beside them.
std::vector<ref::ReferenceNormal> as_strobes(const tb::TlmLineOutcome& line, const std::vector<ref::ReferenceNormal>& reference) {
    std::vector<ref::ReferenceNormal> strobes;
    for (std::size_t k = 0; k < line.normals.size(); ++k) {
        ref::ReferenceNormal n = k < reference.size() ? reference[k] : ref::ReferenceNormal{};
        n.t = line.normals[k].entry.t;
        n.code = line.normals[k].entry.code;
        strobes.push_back(n);
    }
    return strobes;
}
}  // namespace

int run_tlm(const Options& o, const RunRequest& r, output::AtomicFile* csv) {
    reject_pin_only_options(o);
    tb::TlmBenchOptions options;
    options.config = r.config;
    options.clock_period = sc_time(r.clock_ns, sc_core::SC_NS);
    if (o.has("--quantum-ns")) options.quantum = parse_quantum(o);
    tb::TlmBench bench("tb", options, {tb::TlmTarget::tlm_model});
    const long long expected = r.config.variant.strobes_per_line(r.setups.front().pixels);
    if (r.reset_after >= 0) bench.add_line({r.setups.front(), {}, {}, reset_offset(r, options.timing, options.clock_period), {}});
    for (const ref::LineSetup& setup : r.setups) bench.add_line({setup, {}, {}, {}, {}});

    print_literal_notes(std::cout, r.config);
    const bool finished = bench.run();
    const tb::LineInitiator& initiator = bench.initiator(0);
    long long errors = initiator.bus_errors() + (finished ? 0 : 1);
    if (!finished) SC_REPORT_ERROR("normgen/tlm-run", "simulation time budget spent before the initiator finished");

    long long normals = 0, mismatches = 0, wrong_counts = 0;
    const tb::TlmLineOutcome* shown = nullptr;
    std::vector<report::LineRecord> records;
    std::size_t next_setup = 0;
    for (const auto& line : initiator.outcomes()) {
        if (line.status & error_bits) ++errors;
        if (line.reset) continue;
        if (!shown) shown = &line;
        const ref::LineSetup& setup = r.setups[std::min(next_setup++, r.setups.size() - 1)];
        const auto reference = ref::reference_line(setup, r.config.arith, expected);
        records.push_back(report::make_record("tlm", r.config, setup, as_strobes(line, reference)));
        normals += static_cast<long long>(line.normals.size());
        if (static_cast<long long>(line.normals.size()) != expected || line.strobes != line.normals.size()) ++wrong_counts;
        for (std::size_t k = 0; k < line.normals.size() && k < reference.size(); ++k)
            if (line.normals[k].entry.code != reference[k].code || line.normals[k].entry.t != reference[k].t) ++mismatches;
    }
    errors += mismatches + wrong_counts;

    if (shown) {
        const report::LineRecord& record = records.front();
        report::print_setup(std::cout, record);
        if (r.rows > 0) report::print_normals(std::cout, record, r.rows);
        report::print_accuracy(std::cout, record);
        std::cout << "timing: START -> 35 falls " << (shown->done_time - shown->start_time).to_string();
        if (!shown->normals.empty())
            std::cout << ", START -> first strobe on 34 " << (shown->normals.front().time - shown->start_time).to_string();
        if (shown->normals.size() > 1)
            std::cout << ", strobe period " << (shown->normals[1].time - shown->normals[0].time).to_string();
        std::cout << "\n";
        if (csv) {
            report::write_line_csv(csv->stream(), record, {{"clock_ns", std::to_string(r.clock_ns)}});
            csv->commit();
        }
        if (r.line_table) report::print_line_table(std::cout, records);
    }
    std::cout << "tlm: " << initiator.outcomes().size() << " line(s), " << normals << " normals (" << expected
              << " expected per line), " << mismatches << " mismatches against the reference, " << wrong_counts
              << " line(s) with a wrong count\n"
              << "simulated " << sc_core::sc_time_stamp().to_string() << " at a clock period of "
              << options.clock_period.to_string() << "\nresult: " << (errors == 0 ? "PASS" : "FAIL") << " (" << errors
              << " error(s))\n";
    return errors == 0 ? 0 : 1;
}

}  // namespace normgen::cli
