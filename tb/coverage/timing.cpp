#include "coverage/timing.hpp"

#include "coverage/model.hpp"

namespace normgen::coverage {

Covergroup make_timing() {
    Covergroup g("timing");
    g.coverpoint("op10_register").value("register_46", 46).value("register_49", 49);
    // In tb::Op10Outcome's order.
    g.coverpoint("op10_outcome").enumerated({"feedback", "pin_data", "indistinguishable", "neither"});
    g.coverpoint("op10_busy_fall").enumerated({"by_clock", "by_reset"});
    g.cross("op10_register_x_outcome", {"op10_register", "op10_outcome"});
    g.coverpoint("delay_profile").enumerated({"zero", "typical", "custom"});
    return g;
}

void sample_op10(int figure_register, int outcome, bool by_reset) {
    if (!active()) return;
    model().timing.sample({{"op10_register", static_cast<double>(figure_register)},
                           {"op10_outcome", static_cast<double>(outcome)},
                           {"op10_busy_fall", by_reset ? 1.0 : 0.0}});
}

void sample_delay_profile(const pin::DelayProfile& d, int width) {
    if (!active()) return;
    const pin::DelayProfile typical = pin::DelayProfile::typical(width);
    bool is_typical = true;
    for (const char* type : pin::DelayProfile::block_types) is_typical = is_typical && d.of(type) == typical.of(type);
    model().timing.sample({{"delay_profile", d.is_zero() ? 0.0 : is_typical ? 1.0 : 2.0}});
}

}  // namespace normgen::coverage
