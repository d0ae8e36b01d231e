#pragma once
// The circular CORDIC core of the external set-up unit (docs/setup-unit.md): one shift-add
// iteration per clock on F-fraction-bit two's-complement words, shifts by arithmetic right shift
// (floor), a fixed iteration count N and an arctangent table rounded to nearest.
#include <vector>

#include <normgen/ref/fixed_point.hpp>

namespace normgen::ref {
__extension__ typedef unsigned __int128 uwide_t;  // bit patterns of wide_t
}

namespace normgen::ref::cordic {

struct Table {
    int frac_bits = 0;            // F: value = code * 2^-F
    int iterations = 0;           // N
    std::vector<wide_t> atan;     // round(atan(2^-i) 2^F), i = 0 .. N-1
    wide_t inverse_gain = 0;      // round(2^F / K_N), K_N = prod sqrt(1 + 2^-2i)
    long double gain = 0;         // K_N
};

// Throws std::invalid_argument when F is outside [4, max_frac_bits] or N < 2; checks the
// convergence property of the rounded table (docs/setup-unit.md) and throws if it fails.
constexpr int max_frac_bits = 60;  // products of two words stay inside 128 bits
Table make_table(int frac_bits, int iterations);
// make_table's result, built once per thread and (F, N).
const Table& cached_table(int frac_bits, int iterations);

struct Pair {
    wide_t x = 0, y = 0;
};

// Rotation mode: (x, y) turned by the angle z (code, |z| <= pi/2), times K_N.
Pair rotate(Pair v, wide_t z, const Table& table);

// Vectoring mode on x, y >= 0: x becomes K_N |(x, y)|, the angle atan2(y, x) is returned in `angle`.
struct Vectored {
    wide_t norm = 0;   // K_N |v| (F fraction bits)
    wide_t angle = 0;  // atan2(y, x), F fraction bits
};
Vectored vectorize(Pair v, const Table& table);

}  // namespace normgen::ref::cordic
