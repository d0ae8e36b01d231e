#pragma once
// Covergroup `line`: the angle psi between N_A and N_B and the span length n of every line run,
// crossed (docs/coverage.md). Sampled by the scoreboard (pin and rtl) and the TLM line initiator.
#include <optional>

#include "coverage/covergroup.hpp"
#include <normgen/ref/line_setup.hpp>

namespace normgen::coverage {

Covergroup make_line();
// `max_pixels`: counter 14's largest line, when the sampler knows the configuration.
void sample_line(const ref::LineSetup& setup, std::optional<long long> max_pixels);

}  // namespace normgen::coverage
