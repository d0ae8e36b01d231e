#pragma once
// Dropping the low bits of a product, as a multiplier's output wiring does. The same two modes
// as ref::multiplier_product: truncate keeps the floor, nearest adds half an LSB first
// (round half up).
#include <normgen/ref/fixed_point.hpp>

namespace normgen::explore {

inline ref::wide_t cut_low_bits(ref::wide_t value, int bits, ref::Rounding rounding) {
    if (bits <= 0) return value * (ref::wide_t{1} << -bits);  // a left shift of a negative value is UB in C++17
    if (rounding == ref::Rounding::nearest) value += ref::wide_t{1} << (bits - 1);
    return value >> bits;  // arithmetic shift: floor
}

}  // namespace normgen::explore
