#include "slerp_form.hpp"

#include <cmath>

#include "setup_unit_cost.hpp"

namespace normgen::explore {

// The form is an exact-normal unit at one normal per clock: priced as the external unit of
// setup_unit_cost (CORDIC sin/cos, six products), so its trigonometry is counted too.
Cost SlerpForm::cost(const ref::ArithConfig& arith, long long) const {
    Cost c = setup_unit_cost(arith.width, 1, 1);
    c.pipeline_stages = 3;  // sin/cos, multiply, add
    c.setup_normals = 2;    // N_A, N_K
    return c;
}

void SlerpForm::run(const LineInput& line, const ref::ArithConfig& arith, LineMetrics& metrics) const {
    for (long long t = 0; t < line.setup.pixels; ++t) metrics.add(t, quantize_normal(line.ideal.vec(t), arith), false);
}

// Each normal is the unit's code of the ideal itself: setup_error_lsb per component.
std::optional<ErrorBound> SlerpForm::error_bound(const ref::ArithConfig& arith, const BoundDomain& domain) const {
    ErrorBound b;
    b.setup = round_up(std::sqrt(3.0) * arith.lsb() * domain.setup_error_lsb);
    b.span = domain.pixels;
    b.normal = b.setup + 1e-12;
    return b;
}

}  // namespace normgen::explore
