#include <normgen/explore/slerp_form.hpp>

#include <cmath>

#include <normgen/explore/depth_model.hpp>

namespace normgen::explore {

// The normals are the external unit's, one a clock (setup_needs): the datapath holds the output.
Cost SlerpForm::cost(const ref::ArithConfig& arith, long long pixels) const {
    Cost c;
    c.register_bits = 3LL * arith.width;
    c.pipeline_stages = 1;
    c.setup_normals = pixels;
    c.depth_levels = multiply_add_levels(arith.width, arith.width);  // the unit's W x W products and sums
    return c;
}

std::optional<SetupNeeds> SlerpForm::setup_needs(const ref::ArithConfig& arith, const BoundDomain& domain) const {
    SetupNeeds needs = recurrence_setup_needs(*this, arith, domain);
    needs.normals_per_line = domain.pixels;
    return needs;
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
