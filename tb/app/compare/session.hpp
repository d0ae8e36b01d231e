#pragma once
// `normgen compare` end to end: seeded random lines through the TLM model and, behind the
// transactor, the pin-level model in one simulation; the differences and the verdict on `out`.
// Returns the exit code (0 identical, 1 a difference).
#include <ostream>

#include "app/compare/options.hpp"
#include "tlm/random_tlm_lines.hpp"
#include "tlm/tlm_bench.hpp"

namespace normgen::tb {

struct CompareRequest {
    TlmBenchOptions bench;
    RandomLineOptions lines;
    std::size_t shown = 10;  // differences printed
};

// The request of compare's options (app/compare/options declares them): the device, the random lines, the clock.
CompareRequest compare_request(const CompareOptions& options);

int compare_session(const CompareRequest& request, std::ostream& out);

}  // namespace normgen::tb
