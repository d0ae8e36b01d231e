#include "report/literal_notes.hpp"

namespace normgen::report {

void print_literal_notes(std::ostream& out, const DeviceConfig& c) {
    const Variant& v = c.variant;
    auto note = [&out](const char* text) { out << "note: " << text << '\n'; };
    if (c.arith.carry_in == 0)
        note("OP1 carry-in 0: each adder computes B - A - 1, one LSB short per step; the error grows along the line");
    if (v.flip_flop_set == FlipFlopSet::grounded)
        note(
            "OP3 S inputs of flip-flops 39/41 grounded: active-low S holds both set, so 35 stays 1, 34 strobes "
            "every clock and the device can neither be loaded nor stopped");
    if (v.ff41_data == Ff41Data::inverted_q_of_39)
        note("OP4 D of 41 from /Q of 39: the device runs while idle and stops when started");
    if (v.mux_select == MuxSelect::text)
        note("OP5 35 = 0 selects the feedback input: loads on 27/28 store the feedback, not pins 16-21");
    if (v.pin27_wiring == Pin27Wiring::claim)
        note("OP8 claim wiring: register 7 is never loaded (control 1 open), register 4 is written by 27 AND 28");
    if (v.counter_load == CounterLoad::n_minus_2)
        note("OP9 counter loaded with n-2: the borrow comes one strobe late, so n-1 normals are strobed (N(2)..N(n))");
}

}  // namespace normgen::report
