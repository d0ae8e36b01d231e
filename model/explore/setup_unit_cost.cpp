#include "setup_unit_cost.hpp"

namespace normgen::explore {

namespace {
long long ceil_div(long long a, long long b) { return (a + b - 1) / b; }
}  // namespace

Cost setup_unit_cost(int width, long long normals, long long period) {
    const long long w = width;
    const long long cordics = ceil_div(normals * w, period);
    const long long multipliers = ceil_div(normals * 6, period);
    Cost c;
    c.multipliers = static_cast<int>(multipliers);
    c.adders = static_cast<int>(3 * cordics + multipliers);
    c.multiplier_cells = multipliers * w * w;
    c.adder_bits = cordics * 3 * w + multipliers * w;
    c.register_bits = cordics * 3 * w + 6 * w + 3 * w;  // CORDIC state, N_A and N_K, the result
    c.table_bits = w * w;                               // arctangents, shared
    return c;
}

}  // namespace normgen::explore
