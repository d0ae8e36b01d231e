#pragma once
// A run of `normgen run` as a library call: the request's lines through its model, every check
// the model's bench has, and the outcome (records and figures) for report::print_run_report.
// Elaborates a SystemC design: once per process.
#include "report/run_outcome.hpp"
#include "app/run/run_request.hpp"

namespace normgen::tb {

// The pin-level model (or, for RunModel::rtl, the Verilated device in its slot) with the Fig. 5
// driver, scoreboard, handshake, protocol and timing checkers.
report::RunOutcome run_pin(const RunRequest& request);
// The TLM-2.0 model through its register map, its lines checked against the reference here.
report::RunOutcome run_tlm(const RunRequest& request);
// The request's model.
report::RunOutcome run_model(const RunRequest& request);

}  // namespace normgen::tb
