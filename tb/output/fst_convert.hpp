#pragma once
// FST, GTKWave's compressed waveform format, for long runs: `run --vcd FILE.fst` has the tracer
// write VCD into a temporary beside FILE.fst, then GTKWave's vcd2fst converts it into the FST's
// own temporary, which is published with the other outputs (docs/timing.md).
#include <string>

#include "output/atomic_file.hpp"

namespace normgen::output {

bool is_fst_path(const std::string& path);  // ends in ".fst"

// The vcd2fst on PATH; InputError naming `option` if there is none (before any work).
std::string find_vcd2fst(const std::string& option);

// Converts the finished VCD temporary into `fst`'s temporary; std::runtime_error if vcd2fst fails.
void convert_to_fst(const std::string& vcd2fst, AtomicFile& vcd, AtomicFile& fst);

}  // namespace normgen::output
