#include <normgen/pin/multiplier.hpp>

#include <normgen/ref/datapath.hpp>
#include <normgen/pin/process.hpp>

namespace normgen::pin {

Multiplier::Multiplier(sc_core::sc_module_name name, const ref::ArithConfig& arith, sc_core::sc_time delay)
    : sc_module(name), in_1("in_1"), in_2("in_2"), out("out"), arith_(arith), out_driver_(out, delay) {
    spawn_method(*this, &Multiplier::evaluate, "evaluate", {in_1, in_2});
}

void Multiplier::evaluate() {
    out_driver_.write(ref::multiplier_product_of_shifted(in_1.read(), in_2.read(), arith_).code);
}

}  // namespace normgen::pin
