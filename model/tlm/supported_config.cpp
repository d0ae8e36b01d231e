#include <normgen/tlm/supported_config.hpp>

#include <normgen/tlm/register_map.hpp>

namespace normgen::tlm_model {

std::string unsupported_reason(const DeviceConfig& c) {
    const Variant& v = c.variant;
    std::string why;
    auto add = [&why](const char* text) { why += (why.empty() ? "" : "; ") + std::string(text); };
    if (v.flip_flop_set == FlipFlopSet::grounded)
        add("OP3 --ff-set grounded holds flip-flops 39/41 set: 35 never falls, the device cannot be loaded or stopped");
    if (v.ff41_data == Ff41Data::inverted_q_of_39)
        add("OP4 --ff41-d qn: the device runs while idle and stops when started");
    if (v.mux_select == MuxSelect::text)
        add("OP5 --mux-select text: loads on 27/28 store the feedback, not pins 16-21");
    if (v.pin27_wiring == Pin27Wiring::claim) add("OP8 --pin27-wiring claim: register 7 is never loaded");
    return why;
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
