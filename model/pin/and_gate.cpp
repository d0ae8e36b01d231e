#include <normgen/pin/and_gate.hpp>

#include <normgen/pin/process.hpp>

namespace normgen::pin {

AndGate::AndGate(sc_core::sc_module_name name, sc_core::sc_time delay)
    : sc_module(name), in_1("in_1"), in_2("in_2"), out("out"), out_driver_(out, delay) {
    spawn_method(*this, &AndGate::evaluate, "evaluate", {in_1, in_2});
}

void AndGate::evaluate() { out_driver_.write(in_1.read() && in_2.read()); }

}  // namespace normgen::pin
