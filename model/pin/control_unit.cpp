#include <normgen/pin/control_unit.hpp>

namespace normgen::pin {

ControlUnit::ControlUnit(sc_core::sc_module_name name, const Variant& variant, const DelayProfile& delays)
    : sc_module(name),
      in_1("in_1"),
      in_2("in_2"),
      in_3("in_3"),
      in_4("in_4"),
      out_1("out_1"),
      out_2("out_2"),
      out_3("out_3"),
      and_38_("and_38", delays.gate),
      dff_39_("dff_39", variant.start_edge == StartEdge::rising ? ClockEdge::rising : ClockEdge::falling,
              delays.flip_flop),
      inverter_40_("inverter_40", delays.gate),
      dff_41_("dff_41", ClockEdge::rising, delays.flip_flop),
      and_42_("and_42", delays.gate),
      inverter_43_("inverter_43", delays.gate),
      ground_("ground", false),
      logic_1_("logic_1", true),
      and_38_out_("net_and_38_out"),
      q_39_("net_dff_39_q"),
      q_n_39_("net_dff_39_q_n"),
      inverter_40_out_("net_inverter_40_out"),
      q_n_41_("net_dff_41_q_n") {
    // Open point 3: "S inputs grounded" (active-low S held active) or left inactive.
    Wire& set_inputs = variant.flip_flop_set == FlipFlopSet::grounded ? ground_ : logic_1_;

    and_38_.in_1(in_4);
    and_38_.in_2(in_1);
    and_38_.out(and_38_out_);

    dff_39_.d(logic_1_);
    dff_39_.c(in_2);
    dff_39_.s_n(set_inputs);
    dff_39_.r_n(and_38_out_);
    dff_39_.q(q_39_);
    dff_39_.q_n(q_n_39_);

    inverter_40_.in(in_3);
    inverter_40_.out(inverter_40_out_);

    // Open point 4: the netlist wires Q of 39; the text's explanation speaks of its /Q.
    dff_41_.d(variant.ff41_data == Ff41Data::q_of_39 ? q_39_ : q_n_39_);
    dff_41_.c(inverter_40_out_);
    dff_41_.s_n(set_inputs);
    dff_41_.r_n(in_4);
    dff_41_.q(out_2);
    dff_41_.q_n(q_n_41_);

    and_42_.in_1(out_2);
    and_42_.in_2(in_3);
    and_42_.out(out_3);

    inverter_43_.in(out_3);
    inverter_43_.out(out_1);
}

}  // namespace normgen::pin
