#pragma once
// Line-by-line comparison of what two targets gave the same TLM test sequence: response, every
// normal (pixel index, raw codes, the time 34 strobed it), 35's fall, strobe count and STATUS.
// normal_times false: not the time each normal was read (the word path against the block path).
#include <string>
#include <vector>

#include "tlm/line_initiator.hpp"

namespace normgen::tb {

struct OutcomeComparison {
    long long lines = 0, normals = 0;
    long long differences = 0;
    std::vector<std::string> shown;  // the first differences, one sentence each
};

OutcomeComparison compare_outcomes(const std::vector<TlmLineOutcome>& expected, const std::vector<TlmLineOutcome>& got,
                                   std::size_t shown_limit = 10, bool normal_times = true);

}  // namespace normgen::tb
