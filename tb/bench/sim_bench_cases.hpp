#pragma once
// One measured configuration of the simulation-speed benchmark, run in a process of its own
// (SystemC elaborates once per process): the scalar limit (a plain loop, scalar_limit.hpp), the
// native reference arithmetic, the TLM model (with or without a quantum keeper) or the pin-level
// testbench (plain, with VCD, with typical delays, or with the Verilated device, rtl).
#include <string>
#include <vector>

namespace normgen::bench {

struct CaseRequest {
    std::string name;             // one of case_names()
    long long pixels = 256;
    long long lines = 1;
    unsigned long long seed = 1;
    double quantum_ns = 10000;    // tlm_qk: the global quantum
    double min_seconds = 0.3;     // limit, native: repeat the lines until this much time has passed
    std::string vcd_base;         // pin_vcd: the VCD is vcd_base + ".vcd" (removed once its size is taken)
};

struct CaseResult {
    long long normals = 0;            // strobed (simulated) or computed (native) normals, one pass
    long long expected_normals = 0;   // what the variant gives for these lines
    long long errors = 0;             // scoreboard / protocol / bus findings; 0 = bit-exact and clean
    unsigned long long digest = 0;    // NormalDigest of the normals (native, TLM); 0 for the pin level,
                                      // whose scoreboard checks every normal against the reference
    unsigned long long checksum = 0;  // limit, native: fold_codes over the timed loop's normals
    unsigned long long cycles = 0;    // rising edges of clock 32 (pin-level)
    double elaborate_s = 0;           // constructing the model and the lines' jobs
    double run_s = 0;                 // simulating (or computing) one pass, wall clock
    double run_cpu_s = 0;             // the same, CPU time of this process (less hit by a busy machine)
    double normals_per_s = 0;         // normals / run_s
    double simulated_ns = 0;
    double clock_ns = 0;
    long long vcd_bytes = 0;
};

const std::vector<std::string>& case_names();
CaseResult run_case(const CaseRequest& request);

}  // namespace normgen::bench
