#pragma once
// SystemC's reports as a command-line tool prints findings: one line each on standard error,
// "Error: normgen/handshake: ... (at 20 ns in tb.handshake_checker.on_reset_release)", without
// the source location SystemC's own handler adds (a user's question is the pin, not our file).
namespace normgen::tb {

void install_report_handler();

}  // namespace normgen::tb
