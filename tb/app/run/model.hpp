#pragma once
// A run of `normgen run` as a library call: the request's lines through its model, every check
// the model's bench has, and the outcome (records and figures) for report::print_run_report.
// Elaborates a SystemC design: once per process.
#include <ostream>

#include "app/run/request.hpp"
#include "report/run_outcome.hpp"

namespace normgen::tb {

// The pin-level model (or, for Model::rtl, the Verilated device in its slot) with the Fig. 5
// driver, scoreboard, handshake, protocol and timing checkers. `vcd`: the pins' VCD into this
// stream (its owner checks the writes), or none.
report::RunOutcome run_pin(const RunRequest& request, std::ostream* vcd);
// The TLM-2.0 model through its register map, its lines checked against the reference here.
report::RunOutcome run_tlm(const RunRequest& request);

}  // namespace normgen::tb
