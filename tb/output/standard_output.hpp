#pragma once
// Standard output is an output like any other: a report, CSV or netlist lost to a full disk,
// /dev/full or a closed file must not end in exit 0.
namespace normgen::output {

// Flushes std::cout and stdout; InputError "cannot write standard output: ..." if any write failed.
void finish_standard_output();

}  // namespace normgen::output
