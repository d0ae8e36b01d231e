#include "slerp_form.hpp"

#include <cmath>

namespace normgen::explore {

Cost SlerpForm::cost(const ref::ArithConfig& arith, long long) const {
    Cost c;
    c.multipliers = 6;  // N_A cos(t phi) + N_K sin(t phi)
    c.adders = 4;       // three sums and the phase accumulator
    c.multiplier_cells = 6LL * arith.width * arith.width;  // the sin/cos generator is not counted
    c.adder_bits = 4LL * arith.width;
    c.register_bits = 7LL * arith.width;  // N_A, N_K, phase
    c.pipeline_stages = 3;  // sin/cos, multiply, add
    c.setup_normals = 2;    // N_A, N_K
    return c;
}

void SlerpForm::run(const LineInput& line, const ref::ArithConfig& arith, LineMetrics& metrics) const {
    for (long long t = 0; t < line.setup.pixels; ++t) metrics.add(t, quantize_normal(line.ideal.vec(t), arith), false);
}

// Each normal is the nearest code of the ideal itself: half an LSB per component.
std::optional<ErrorBound> SlerpForm::error_bound(const ref::ArithConfig& arith, long long, PsiRange) const {
    ErrorBound b;
    b.setup = round_up(std::sqrt(3.0) * arith.lsb() / 2);
    b.normal = b.setup + 1e-12;
    return b;
}

}  // namespace normgen::explore
