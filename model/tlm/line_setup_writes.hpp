#pragma once
// The writes that load a line's set-up into the input registers of the register map: N(0), N(1)
// as LO/HI pairs per axis, COS, COUNT (docs/tlm.md), in the order every initiator makes them.
#include <cstdint>

#include <normgen/ref/line_setup.hpp>
#include <normgen/tlm/register_map.hpp>

namespace normgen::tlm_model {

// `write(offset, value)` is the initiator's own 32-bit register write, `offset` from the map's base.
template <typename Write>
void write_line_setup(const ref::LineSetup& setup, Write&& write) {
    auto write_code = [&write](std::uint32_t lo, ref::code_t code) {  // codes are up to 48 bits: LO, HI
        write(lo, static_cast<std::uint32_t>(code));
        write(lo + 4, static_cast<std::uint32_t>(static_cast<std::uint64_t>(code) >> 32));
    };
    for (int axis = 0; axis < 3; ++axis) {
        write_code(reg::lo(reg::n0_base, axis), setup.n0[axis]);
        write_code(reg::lo(reg::n1_base, axis), setup.n1[axis]);
    }
    write_code(reg::cos_lo, setup.cos_code);
    write(reg::count, static_cast<std::uint32_t>(setup.counter));
}

}  // namespace normgen::tlm_model
