#include <normgen/pin/d_flip_flop.hpp>

#include <normgen/pin/process.hpp>

namespace normgen::pin {

DFlipFlop::DFlipFlop(sc_core::sc_module_name name, ClockEdge edge, sc_core::sc_time delay)
    : sc_module(name),
      d("d"),
      c("c"),
      s_n("s_n"),
      r_n("r_n"),
      q("q"),
      q_n("q_n"),
      edge_(edge),
      q_driver_(q, delay),
      q_n_driver_(q_n, delay) {
    spawn_method(*this, &DFlipFlop::evaluate, "evaluate", {s_n, r_n, edge == ClockEdge::rising ? c.pos() : c.neg()});
}

void DFlipFlop::evaluate() {
    const bool set = !s_n.read(), reset = !r_n.read();
    if (set && reset) {
        state_ = true;
        q_driver_.write(true);
        q_n_driver_.write(true);
        return;
    }
    if (set) state_ = true;
    else if (reset) state_ = false;
    else if (edge_ == ClockEdge::rising ? c.posedge() : c.negedge()) state_ = d.read();
    q_driver_.write(state_);
    q_n_driver_.write(!state_);
}

}  // namespace normgen::pin
