#include <normgen/tlm/supported_config.hpp>

#include <normgen/tlm/register_map.hpp>

namespace normgen::tlm_model {

namespace {
struct Broken {
    std::string field, reason;
};

std::vector<Broken> broken_open_points(const Variant& v) {
    std::vector<Broken> broken;
    if (v.flip_flop_set == FlipFlopSet::grounded)
        broken.push_back({"flip_flop_set",
                          "OP3 flip_flop_set grounded holds flip-flops 39/41 set: 35 never falls, "
                          "the device cannot be loaded or stopped"});
    if (v.ff41_data == Ff41Data::inverted_q_of_39)
        broken.push_back({"ff41_data", "OP4 ff41_data qn: the device runs while idle and stops when started"});
    if (v.mux_select == MuxSelect::text)
        broken.push_back({"mux_select", "OP5 mux_select text: loads on 27/28 store the feedback, not pins 16-21"});
    if (v.pin27_wiring == Pin27Wiring::claim)
        broken.push_back({"pin27_wiring", "OP8 pin27_wiring claim: register 7 is never loaded"});
    return broken;
}
}  // namespace

std::string unsupported_reason(const DeviceConfig& c) {
    std::string why;
    for (const Broken& b : broken_open_points(c.variant)) why += (why.empty() ? "" : "; ") + b.reason;
    return why;
}

std::vector<std::string> unsupported_fields(const DeviceConfig& c) {
    std::vector<std::string> fields;
    for (const Broken& b : broken_open_points(c.variant)) fields.push_back(b.field);
    return fields;
}

std::uint32_t variant_register(const DeviceConfig& c) {
    using namespace variant_bits;
    const Variant& v = c.variant;
    std::uint32_t bits = 0;
    if (c.arith.carry_in) bits |= carry_in;
    if (c.arith.rounding == ref::Rounding::nearest) bits |= rounding_nearest;
    if (v.counter_load == CounterLoad::n_minus_2) bits |= counter_load_n2;
    if (v.start_edge == StartEdge::leading_falling) bits |= start_falling;
    if (v.flip_flop_set == FlipFlopSet::grounded) bits |= ff_set_grounded;
    if (v.ff41_data == Ff41Data::inverted_q_of_39) bits |= ff41_from_qn;
    if (v.mux_select == MuxSelect::text) bits |= mux_text;
    if (v.pin27_wiring == Pin27Wiring::claim) bits |= pin27_claim;
    return bits;
}

}  // namespace normgen::tlm_model
