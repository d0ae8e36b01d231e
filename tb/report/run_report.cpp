#include "report/run_report.hpp"

#include "report/literal_notes.hpp"
#include "report/text_report.hpp"
#include "report/timing_report.hpp"

namespace normgen::report {

namespace {
void print_handshake(std::ostream& out, const tb::HandshakeFigures& f, const Variant& v, long long pixels) {
    out << "handshake: strobes per line";
    for (long long s : f.strobes_per_line) out << ' ' << s;
    out << " (counter loaded with " << v.counter_value(pixels) << "; " << v.strobes_per_line(pixels)
        << " expected, intended n-2 = " << pixels - 2 << ")\n"
        << "  Start -> 35 rises: " << f.start_to_busy.to_string() << "\n"
        << "  strobe period on 34: " << f.strobe_period.to_string() << ", width: " << f.strobe_width.to_string()
        << "\n  last strobe -> 35 falls: " << f.last_strobe_to_idle.to_string() << '\n';
}

void print_scoreboard(std::ostream& out, const tb::ScoreboardSummary& s) {
    out << "scoreboard: " << s.lines << " line(s), " << s.normals << " normals, " << s.mismatches
        << " mismatches against the reference; wraps: " << s.result_overflows << " wrong components, "
        << s.product_overflows << " products, " << s.adder_overflows << " sums";
    if (s.first_overflow_t)
        out << ", first at pixel t=" << *s.first_overflow_t << " (" << s.first_overflow_blocks << ")";
    out << "\n";
}

void print_tlm_timing(std::ostream& out, const TlmFindings& t) {
    out << "timing: START -> 35 falls " << t.start_to_done.to_string();
    if (t.start_to_first_strobe) out << ", START -> first strobe on 34 " << t.start_to_first_strobe->to_string();
    if (t.strobe_period) out << ", strobe period " << t.strobe_period->to_string();
    out << "\n";
}

void print_tlm_counts(std::ostream& out, const TlmFindings& t) {
    out << "tlm: " << t.lines << " line(s), " << t.normals << " normals (" << t.expected_per_line
        << " expected per line), " << t.mismatches << " mismatches against the reference, " << t.wrong_counts
        << " line(s) with a wrong count\n";
}
}  // namespace

void print_run_preamble(std::ostream& out, const DeviceConfig& config, const pin::DelayProfile* delays) {
    print_literal_notes(out, config);
    if (delays) print_delays(out, *delays);
}

void print_run_report(std::ostream& out, const DeviceConfig& config, const RunOutcome& o,
                      const RunReportLayout& layout) {
    if (o.shown) {
        const ref::LineRecord& record = o.records[*o.shown];
        print_setup(out, record);
        if (layout.rows > 0) print_normals(out, record, layout.rows);
        print_accuracy(out, record);
        if (o.tlm) print_tlm_timing(out, *o.tlm);
    }
    if (layout.line_table && (o.pin || o.shown)) print_line_table(out, o.records);
    if (o.pin) {
        print_handshake(out, o.pin->handshake, config.variant, layout.pixels);
        if (o.pin->timing) print_timing(out, *o.pin->timing);
        print_scoreboard(out, o.pin->scoreboard);
    }
    if (o.tlm) print_tlm_counts(out, *o.tlm);
    out << "simulated " << o.end_time.to_string() << " at a clock period of " << o.clock_period.to_string()
        << "\nresult: " << (o.errors == 0 ? "PASS" : "FAIL") << " (" << o.errors << " error(s))\n";
    print_verdict(out, o.records, layout.target_shade8, layout.target_option, layout.widths_command);
}

}  // namespace normgen::report
