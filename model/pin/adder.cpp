#include <normgen/pin/adder.hpp>

#include <normgen/ref/datapath.hpp>
#include <normgen/pin/process.hpp>

namespace normgen::pin {

Adder::Adder(sc_core::sc_module_name name, int width, sc_core::sc_time delay)
    : sc_module(name),
      in_a("in_a"),
      in_b("in_b"),
      carry_in("carry_in"),
      out("out"),
      width_(width),
      out_driver_(out, delay) {
    spawn_method(*this, &Adder::evaluate, "evaluate", {in_a, in_b, carry_in});
}

void Adder::evaluate() {
    out_driver_.write(ref::adder_sum(in_a.read(), in_b.read(), carry_in.read() ? 1 : 0, width_).code);
}

}  // namespace normgen::pin
