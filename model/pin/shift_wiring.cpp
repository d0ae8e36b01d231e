#include <normgen/pin/shift_wiring.hpp>

#include <normgen/pin/process.hpp>

namespace normgen::pin {

ShiftWiring::ShiftWiring(sc_core::sc_module_name name) : sc_module(name), in("in"), bit_0("bit_0"), out("out") {
    spawn_method(*this, &ShiftWiring::connect, "connect", {in, bit_0});
}

void ShiftWiring::connect() {
    out.write(static_cast<bus_t>(static_cast<std::uint64_t>(in.read()) << 1) | (bit_0.read() ? 1 : 0));
}

}  // namespace normgen::pin
