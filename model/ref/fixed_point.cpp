#include <normgen/ref/fixed_point.hpp>

#include <cmath>

#include <normgen/ref/input_error.hpp>

namespace normgen::ref {

double ArithConfig::lsb() const { return std::ldexp(1.0, -frac_bits()); }
double ArithConfig::cos_lsb() const { return std::ldexp(1.0, -cos_frac_bits()); }

void ArithConfig::validate() const {
    auto check = [](int v, const char* field) {
        if (v < min_width || v > max_width)
            throw FieldError({field}, std::string(field) + " must be in [" + std::to_string(min_width) + ", " +
                                          std::to_string(max_width) + "], got " + std::to_string(v));
    };
    check(width, "width");
    check(cos_width, "cos_width");
    if (carry_in != 0 && carry_in != 1)
        throw FieldError({"carry_in"}, "carry_in must be 0 or 1, got " + std::to_string(carry_in));
}

std::string to_string(Rounding r) { return r == Rounding::truncate ? "truncate" : "nearest"; }

Rounding parse_rounding(const std::string& text) {
    if (text == "truncate") return Rounding::truncate;
    if (text == "nearest") return Rounding::nearest;
    throw FieldError({"rounding"}, "rounding must be truncate or nearest, got '" + text + "'");
}

// In double, exactly: a product by a power of two and std::round are exact, and every code of up
// to 48 bits is a double.
code_t quantize(double value, int frac_bits, code_t min_code, code_t max_code) {
    const double scaled = std::round(value * std::ldexp(1.0, frac_bits));
    if (scaled >= static_cast<double>(max_code)) return max_code;
    if (scaled <= static_cast<double>(min_code)) return min_code;
    return static_cast<code_t>(scaled);
}

double decode(code_t code, int frac_bits) { return std::ldexp(static_cast<double>(code), -frac_bits); }

}  // namespace normgen::ref
