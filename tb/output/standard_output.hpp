#pragma once
// Standard output is an output like any other: a report, CSV or netlist lost to a full disk,
// /dev/full or a closed file must not end in exit 0.
#include <ostream>

namespace normgen::output {

// Flushes std::cout and stdout; InputError "cannot write standard output: ..." if any write failed.
void finish_standard_output();
// The same after `what` was written to it: "writing the summary: cannot write standard output: ...".
void finish_standard_output(const char* what);

// Where a command prints its report: standard output, or with `quiet` nowhere (and no "wrote"
// lines on standard error); errors and exit codes are the same either way.
std::ostream& report_stream(bool quiet);

}  // namespace normgen::output
