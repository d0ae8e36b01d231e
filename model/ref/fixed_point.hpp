#pragma once
// Number formats of the datapath (open point 2, docs/number-formats.md).
//
// Normal registers 3/4/7/8/11/12, adders 1/5/9 and pins 16-21, 24-26: W-bit two's complement,
// frac_bits = W - 2 (value = code / 2^(W-2), range [-2, 2)): one integer bit of headroom
// because the fixed-point recurrence overshoots |N| = 1.
// Register 13 (cos phi, pin 22): C-bit unsigned, cos_frac_bits = C - 1 (range [0, 2)), so that
// cos phi = 1 (psi = 0) is representable.
#include <cstdint>
#include <string>

namespace normgen::ref {

using code_t = std::int64_t;   // a register value, sign-extended from its width
__extension__ typedef __int128 wide_t;  // multiplier products: (W+1) + C <= 97 bits

constexpr int min_width = 6;
constexpr int max_width = 48;
constexpr int min_counter_width = 2;
constexpr int max_counter_width = 32;

enum class Rounding { truncate, nearest };

struct ArithConfig {
    int width = 24;        // W
    int cos_width = 24;    // C
    Rounding rounding = Rounding::nearest;
    int carry_in = 0;      // carry-in of adders 1/5/9 (open point 1: the patent ties it to 0)

    int frac_bits() const { return width - 2; }
    int cos_frac_bits() const { return cos_width - 1; }
    code_t max_code() const { return (code_t{1} << (width - 1)) - 1; }
    code_t min_code() const { return -(code_t{1} << (width - 1)); }
    code_t cos_max_code() const { return (code_t{1} << cos_width) - 1; }
    double lsb() const;      // value of one LSB of a normal register
    double cos_lsb() const;  // value of one LSB of register 13

    void validate() const;   // throws FieldError naming the field (width, cos_width, carry_in) and the allowed range
};

std::string to_string(Rounding r);
Rounding parse_rounding(const std::string& text);  // "truncate" | "nearest"

inline std::uint64_t low_mask(int bits) { return bits >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << bits) - 1; }

// Two's complement wrap of any integer to `bits` bits, returned sign-extended.
inline code_t wrap_signed(wide_t value, int bits) {
    const std::uint64_t raw = static_cast<std::uint64_t>(value) & low_mask(bits);
    const std::uint64_t sign = std::uint64_t{1} << (bits - 1);
    return static_cast<code_t>((raw ^ sign) - sign);
}

inline bool fits_signed(wide_t value, int bits) {
    const wide_t limit = wide_t{1} << (bits - 1);
    return value >= -limit && value < limit;
}

// The W-bit pattern a bus carries (what a pin or the VCD shows), and back.
inline std::uint64_t to_raw(code_t code, int bits) { return static_cast<std::uint64_t>(code) & low_mask(bits); }
inline code_t from_raw(std::uint64_t raw, int bits) { return wrap_signed(static_cast<wide_t>(raw), bits); }

// Nearest code of a real value (ties away from zero), saturated to the format.
code_t quantize(double value, int frac_bits, code_t min_code, code_t max_code);
double decode(code_t code, int frac_bits);

}  // namespace normgen::ref
