#pragma once
// What sim_bench makes of its children's rows: sim_bench.json and sim_bench.csv, and the printed
// summary (medians, ratios to the native baseline, the targets met or missed, scaling).
#include <filesystem>
#include <iosfwd>
#include <vector>

#include "bench/bench_json.hpp"

namespace normgen::bench {

struct BenchResults {
    Fields machine;            // cores, cpu, memory, load, the run's parameters
    std::vector<Fields> rows;  // one per child: its JSON fields plus group, repeat, peak RSS, exit
};

// Ratios of the throughput medians of one run (limit, native, TLM, pin level), as in sim_bench.json.
Fields ratios(const BenchResults& results);
void write_results(const std::filesystem::path& dir, const BenchResults& results);
void print_summary(std::ostream& out, const BenchResults& results);

}  // namespace normgen::bench
