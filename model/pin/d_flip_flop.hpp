#pragma once
// D flip-flop with active-low asynchronous set and reset (one half of a 7474 / K155TM2):
// S = R = 0 drives both Q and /Q high. The clock edge is rising (7474) unless the variant asks
// for the falling edge (open point 6, flip-flop 39 only).
#include <normgen/pin/delay_profile.hpp>
#include <normgen/pin/output_driver.hpp>
#include <normgen/pin/types.hpp>

namespace normgen::pin {

enum class ClockEdge { rising, falling };

class DFlipFlop : public sc_core::sc_module {
public:
    WireIn d, c, s_n, r_n;
    WireOut q, q_n;

    DFlipFlop(sc_core::sc_module_name name, ClockEdge edge, sc_core::sc_time delay);
    ClockEdge edge() const { return edge_; }

private:
    void evaluate();
    ClockEdge edge_;
    bool state_ = false;
    OutputDriver<bool> q_driver_, q_n_driver_;
};

}  // namespace normgen::pin
