#include <normgen/pin/inverter.hpp>

#include <normgen/pin/process.hpp>

namespace normgen::pin {

Inverter::Inverter(sc_core::sc_module_name name, sc_core::sc_time delay)
    : sc_module(name), in("in"), out("out"), out_driver_(out, delay) {
    spawn_method(*this, &Inverter::evaluate, "evaluate", {in});
}

void Inverter::evaluate() { out_driver_.write(!in.read()); }

}  // namespace normgen::pin
