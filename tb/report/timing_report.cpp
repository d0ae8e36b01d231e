#include "report/timing_report.hpp"

#include <iomanip>
#include <map>
#include <sstream>

namespace normgen::report {

void print_delays(std::ostream& out, const pin::DelayProfile& delays) {
    if (delays.is_zero()) {
        out << "delays: zero (cycle view: every block output in the next delta cycle)\n";
        return;
    }
    out << "delays:";
    for (const char* type : pin::DelayProfile::block_types) out << ' ' << type << ' ' << delays.of(type).to_string();
    out << '\n';
}

namespace {
std::string count_of(const tb::ErrorLog& log, const char* kind) { return std::to_string(log.count(kind)); }

// "registers 3/7/11 (46)" for Fig. 3, "registers 4/8/12 (49)" for Fig. 4.
const char* register_group(int figure_register) {
    return figure_register == 46 ? "registers 3/7/11 (register 46, mux 44)" : "registers 4/8/12 (register 49, mux 47)";
}

// `windowed`: set-up/hold windows the race opens, counted instead of reported (harmless: the write
// is the line's last and its result is reloaded before the next Start).
void print_op10(std::ostream& out, const std::vector<tb::Op10Capture>& captures, long long windowed) {
    // outcome and skew range per register group, for the clock-edge race only (a reset on 33 is
    // a different cause and is counted apart).
    struct Summary {
        std::map<std::string, int> outcomes;
        std::optional<double> skew_min, skew_max;
    };
    std::map<int, Summary> groups;
    long long by_reset = 0;
    for (const auto& c : captures) {
        if (c.by_reset) {
            ++by_reset;
            continue;
        }
        Summary& s = groups[c.figure_register];
        ++s.outcomes[tb::to_string(c.outcome)];
        if (const auto skew = c.mux_skew_ns()) {
            s.skew_min = s.skew_min ? std::min(*s.skew_min, *skew) : *skew;
            s.skew_max = s.skew_max ? std::max(*s.skew_max, *skew) : *skew;
        }
    }
    if (groups.empty()) {
        out << "  OP10 race: 35 never fell on a write edge of 36 (no line ended)\n";
        return;
    }
    out << "  OP10 race (35 falls on the clock edge of the last rising edge of 36), measured";
    if (windowed)
        out << " (" << windowed << " set-up/hold windows it opens are not violations: the write is the line's last)";
    out << ":\n";
    for (const auto& [reg, s] : groups) {
        out << "    " << register_group(reg) << ':';
        const char* sep = " ";
        for (const auto& [outcome, n] : s.outcomes) {
            out << sep << n << " x " << outcome;
            sep = ", ";
        }
        if (s.skew_min) {
            std::ostringstream skew;
            skew << std::fixed << std::setprecision(3) << *s.skew_min;
            if (*s.skew_max != *s.skew_min) skew << " .. " << *s.skew_max;
            out << "; mux output switched " << skew.str() << " ns after the write edge";
            if (*s.skew_max == 0) out << " (same instant: delta-cycle order decides)";
        }
        out << '\n';
    }
    if (by_reset)
        out << "    (" << by_reset << " further register writes raced a reset on 33 that ended a line early)\n";
}
}  // namespace

void print_timing(std::ostream& out, const TimingFindings& findings) {
    const auto& l = findings.limits;
    const auto& e = findings.errors;
    out << "timing checks (set-up " << l.setup.to_string() << ", hold " << l.hold.to_string() << ", min pulse "
        << l.min_pulse.to_string() << "): " << findings.checked_edges << " edges checked; violations: set-up "
        << count_of(e, "setup") << ", hold " << count_of(e, "hold") << ", race " << count_of(e, "race") << ", glitch "
        << count_of(e, "glitch") << ", paths " << count_of(e, "path") << ", handshake limits "
        << e.count("strobe-period") + e.count("strobe-width") + e.count("start-late") + e.count("end-late") << '\n';
    if (findings.ready_to_load.samples > 0)  // only runs of several lines load again after 35 falls
        out << "  35 falls -> next load (27 rises): " << findings.ready_to_load.to_string() << '\n';
    double min_period = 0;
    for (const auto& p : findings.paths) min_period = std::max(min_period, p.min_period_ns);
    if (min_period > 0) {
        out << "  clocked paths (from the delay profile):\n";
        for (const auto& p : findings.paths) out << "    " << tb::describe(p) << '\n';
        out << "  minimum clock period for these delays: " << min_period << " ns\n";
    }
    if (findings.watches_registers) print_op10(out, findings.op10, e.warnings("op10-race"));
    else out << "  OP10 race: not watched (no inner nets: registers 46/49 are inside the Verilated device)\n";
}

}  // namespace normgen::report
