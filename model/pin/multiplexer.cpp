#include <normgen/pin/multiplexer.hpp>

#include <normgen/pin/process.hpp>

namespace normgen::pin {

Multiplexer::Multiplexer(sc_core::sc_module_name name, MuxSelect polarity, sc_core::sc_time delay)
    : sc_module(name),
      in_1("in_1"),
      in_2("in_2"),
      select("select"),
      out("out"),
      zero_selects_in_1_(polarity == MuxSelect::working),
      out_driver_(out, delay) {
    spawn_method(*this, &Multiplexer::evaluate, "evaluate", {in_1, in_2, select});
}

void Multiplexer::evaluate() {
    const bool pass_in_1 = select.read() != zero_selects_in_1_;
    out_driver_.write(pass_in_1 ? in_1.read() : in_2.read());
}

}  // namespace normgen::pin
