#include <normgen/explore/gate_cost.hpp>

namespace normgen::explore {

double cost_ge(const Cost& c, const GatePrices& p) {
    return p.multiplier_cell * static_cast<double>(c.multiplier_cells) +
           p.adder_bit * static_cast<double>(c.adder_bits) + p.register_bit * static_cast<double>(c.register_bits) +
           p.table_bit * static_cast<double>(c.table_bits) + p.mux_bit * static_cast<double>(c.shifter_mux_bits) +
           c.setup_extra_ge;
}

}  // namespace normgen::explore
