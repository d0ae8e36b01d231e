#include "coverage/configuration.hpp"

#include "coverage/model.hpp"

namespace normgen::coverage {

namespace {
// minimum, small, 16..32, above 32, maximum: the bins of W and of C.
void width_bins(Coverpoint& cp) {
    cp.value("min_6", ref::min_width)
        .range("small_7_to_15", ref::min_width + 1, 15)
        .range("16_to_32", 16, 32)
        .range("above_32", 33, ref::max_width - 1)
        .value("max_48", ref::max_width);
}
}  // namespace

Covergroup make_configuration() {
    Covergroup g("configuration");
    width_bins(g.coverpoint("width"));
    width_bins(g.coverpoint("cos_width"));
    g.coverpoint("rounding").enumerated({"truncate", "nearest"});
    g.coverpoint("carry_in").enumerated({"0", "1"});
    g.coverpoint("variant").enumerated({"patent", "corrected"}).value("custom", 2, BinKind::ignore);
    g.cross("rounding_x_carry_in_x_variant", {"rounding", "carry_in", "variant"});
    // The open points' switches, each value (docs/open-points.md), in the enums' order.
    g.coverpoint("op3_flip_flop_set").enumerated({"grounded", "inactive"});
    g.coverpoint("op4_ff41_data").enumerated({"q_of_39", "inverted_q_of_39"});
    g.coverpoint("op5_mux_select").enumerated({"text", "working"});
    g.coverpoint("op6_start_edge").enumerated({"leading_falling", "rising"});
    g.coverpoint("op8_pin27_wiring").enumerated({"description", "claim"});
    g.coverpoint("op9_counter_load").enumerated({"n_minus_2", "n_minus_3"});
    g.coverpoint("counter_width")
        .value("min_2", ref::min_counter_width)
        .range("3_to_15", ref::min_counter_width + 1, 15)
        .value("16", 16)
        .range("17_to_31", 17, ref::max_counter_width - 1)
        .value("max_32", ref::max_counter_width);
    g.coverpoint("model").enumerated({"pin", "rtl", "tlm"});
    return g;
}

void sample_configuration(const DeviceConfig& c, DeviceSlot slot) {
    if (!active()) return;
    const Variant& v = c.variant;
    const double variant = v.name == "patent" ? 0 : v.name == "corrected" ? 1 : 2;
    auto e = [](auto value) { return static_cast<double>(value); };
    model().configuration.sample({{"width", e(c.arith.width)},
                                  {"cos_width", e(c.arith.cos_width)},
                                  {"rounding", c.arith.rounding == ref::Rounding::truncate ? 0.0 : 1.0},
                                  {"carry_in", e(c.arith.carry_in)},
                                  {"variant", variant},
                                  {"op3_flip_flop_set", e(v.flip_flop_set)},
                                  {"op4_ff41_data", e(v.ff41_data)},
                                  {"op5_mux_select", e(v.mux_select)},
                                  {"op6_start_edge", e(v.start_edge)},
                                  {"op8_pin27_wiring", e(v.pin27_wiring)},
                                  {"op9_counter_load", e(v.counter_load)},
                                  {"counter_width", e(c.counter_width)},
                                  {"model", e(slot)}});
}

}  // namespace normgen::coverage
