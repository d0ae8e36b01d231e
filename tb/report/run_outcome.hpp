#pragma once
// What a run of `normgen run` produced, kept after its simulation is gone: every line's record,
// the one shown in full, and each model's own figures (the pin-level checkers', the TLM
// initiator's counts). tb::run_pin / tb::run_tlm fill it; print_run_report prints it.
#include <systemc>

#include <optional>
#include <vector>

#include "sim/error_log.hpp"
#include "sim/handshake_checker.hpp"
#include <normgen/ref/line_record.hpp>
#include "sim/scoreboard.hpp"
#include "sim/timing_checker.hpp"
#include "sim/timing_paths.hpp"

namespace normgen::report {

// The timing checker's verdict: limits, counts per kind, clocked paths, the OP10 race.
struct TimingFindings {
    tb::TimingLimits limits;
    long long checked_edges = 0;
    tb::TimeRange ready_to_load;
    tb::ErrorLog errors;
    std::vector<tb::TimingPath> paths;
    std::vector<tb::Op10Capture> op10;
    bool watches_registers = true;  // false with the Verilated device: no inner nets to watch
};

struct PinFindings {
    tb::HandshakeFigures handshake;
    std::optional<TimingFindings> timing;
    tb::ScoreboardSummary scoreboard;
};

// The TLM run's own scoreboard: its lines against the reference, and the shown line's timing.
struct TlmFindings {
    long long lines = 0, normals = 0, expected_per_line = 0, mismatches = 0, wrong_counts = 0;
    sc_core::sc_time start_to_done;
    std::optional<sc_core::sc_time> start_to_first_strobe, strobe_period;
};

struct RunOutcome {
    long long errors = 0;  // 0: every check held
    std::vector<ref::LineRecord> records;
    std::optional<std::size_t> shown;  // the record printed in full and written as CSV
    sc_core::sc_time end_time, clock_period;
    std::optional<PinFindings> pin;
    std::optional<TlmFindings> tlm;
};

}  // namespace normgen::report
