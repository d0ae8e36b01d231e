#include <normgen/pin/two_input_register.hpp>

namespace normgen::pin {

namespace {
bool is_fig3(RegisterFigure f) { return f == RegisterFigure::fig3_inverted; }
}  // namespace

TwoInputRegister::TwoInputRegister(sc_core::sc_module_name name, RegisterFigure figure, int width, MuxSelect polarity,
                                   const DelayProfile& delays)
    : sc_module(name),
      data_1("data_1"),
      data_2("data_2"),
      control_1("control_1"),
      control_2("control_2"),
      control_3("control_3"),
      out(is_fig3(figure) ? "out_n" : "out"),
      mux_(is_fig3(figure) ? "mux_44" : "mux_47", polarity, delays.mux),
      gate_(is_fig3(figure) ? "and_45" : "and_48", delays.gate),
      storage_(is_fig3(figure) ? "register_46" : "register_49", width, Coding::twos_complement,
               is_fig3(figure) ? RegisterOutput::inverted : RegisterOutput::direct, delays.reg),
      mux_out_(is_fig3(figure) ? "net_mux_44_out" : "net_mux_47_out"),
      write_(is_fig3(figure) ? "net_and_45_out" : "net_and_48_out") {
    mux_.in_1(data_1);
    mux_.in_2(data_2);
    mux_.select(control_3);
    mux_.out(mux_out_);
    gate_.in_1(control_1);
    gate_.in_2(control_2);
    gate_.out(write_);
    storage_.data(mux_out_);
    storage_.write(write_);
    storage_.out(out);
}

}  // namespace normgen::pin
