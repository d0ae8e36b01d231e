#pragma once
// The testbench's coverage model: the six covergroups of docs/coverage.md, one per process, built
// on first use with every bin (so every database has every bin, hit or not), and whether this
// process samples at all. Sampling is on when NORMGEN_COVERAGE_DIR is set (test binaries, and
// every normgen child of a CLI test: each process writes DIR/<program>-<hash of its command line
// and directory>.xml at exit) or when a command was given --coverage FILE (coverage/output.hpp).
#include <string>
#include <vector>

#include "coverage/covergroup.hpp"

namespace normgen::coverage {

struct Model {
    Covergroup line, configuration, handshake, misuse, tlm, timing;
    // The history node's testStatus: false once a testbench's checkers found errors (expected or
    // not: a misuse run's too) or a command ended with a non-zero status.
    bool passed = true;
    Model();
    std::vector<const Covergroup*> all() const { return {&line, &configuration, &handshake, &misuse, &tlm, &timing}; }
};

bool active();         // the sampling hooks return at once when this is false
// --coverage FILE (or a test, with an empty name): sample in this process.
void activate(const std::string& database = "");
Model& model();
void mark_failed();  // a run of this process failed its checks (Model::passed)

// Where a Verilated device with Verilator's coverage writes its coverage.dat: beside --coverage
// FILE (FILE less .xml, then -verilator.dat); empty without --coverage. Not under
// NORMGEN_COVERAGE_DIR alone: a Verilated build with coverage is a cache entry of its own, built
// at run time, which the suites' rtl tests should not wait for.
std::string verilator_coverage_file();

// The process's command line (from /proc/self/cmdline), for the database's history node.
std::string command_line();

}  // namespace normgen::coverage
