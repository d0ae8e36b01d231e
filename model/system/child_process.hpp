#pragma once
// A helper program normgen runs and waits for (vcd2fst, verilator, the compiler), as a child
// that ends with normgen: in a process group of its own, which normgen's signal handler
// (temporaries.hpp) terminates and reaps before it removes the temporaries, and with
// PR_SET_PDEATHSIG, so even a SIGKILLed normgen leaves no helper running on alone.
#include <string>
#include <vector>

namespace normgen::output {

struct ChildOutput {
    std::string path;         // standard output goes here ("" keeps normgen's), appended
    bool with_stderr = false; // standard error too (a build log)
};

// Runs argv[0] (searched on PATH if it has no '/') to its end; its exit code, or -1 when it could
// not be started or ended by a signal.
int run_child(const std::vector<std::string>& argv, const ChildOutput& output);

}  // namespace normgen::output
