#include "trace/decimal_copy.hpp"

namespace normgen::trace {

namespace {
__extension__ typedef unsigned __int128 uwide;  // |code| 10^d < 2^64 10^19 fits
}  // namespace

int decimal_digits(int fraction_bits) {
    uwide power = 1;
    int digits = 0;
    while (power < (static_cast<uwide>(1) << fraction_bits)) {
        power *= 10;
        ++digits;
    }
    return digits;
}

DecimalFormat decimal_format(int fraction_bits) {
    DecimalFormat format{fraction_bits, decimal_digits(fraction_bits), 1};
    for (int i = 0; i < format.digits; ++i) format.scale *= 10;
    return format;
}

// By hand, not printf: the VCD writes one copy per change of every fixed-point bus.
std::size_t write_decimal(long code, const DecimalFormat& format, char* out) {
    const unsigned long magnitude =
        code < 0 ? 0ul - static_cast<unsigned long>(code) : static_cast<unsigned long>(code);
    // round(|code| 10^d / 2^f) in 64 bits when the product fits, else in 128.
    unsigned long long whole, part;
    if (magnitude < (1ul << 32) && format.scale < (1ull << 31)) {
        const unsigned long long half = format.fraction == 0 ? 0 : 1ull << (format.fraction - 1);
        const unsigned long long scaled = (magnitude * format.scale + half) >> format.fraction;
        whole = scaled / format.scale;
        part = scaled % format.scale;
    } else {
        const uwide half = format.fraction == 0 ? 0 : static_cast<uwide>(1) << (format.fraction - 1);
        const uwide scaled = (static_cast<uwide>(magnitude) * format.scale + half) >> format.fraction;
        whole = static_cast<unsigned long long>(scaled / format.scale);
        part = static_cast<unsigned long long>(scaled % format.scale);
    }
    char* p = out;
    if (code < 0 && (whole != 0 || part != 0)) *p++ = '-';
    char digits[20];
    int n = 0;
    do {
        digits[n++] = static_cast<char>('0' + whole % 10);
        whole /= 10;
    } while (whole != 0);
    while (n > 0) *p++ = digits[--n];
    int kept = format.digits;  // decimals up to the last nonzero one
    for (; kept > 0 && part % 10 == 0; --kept) part /= 10;
    if (kept > 0) {
        *p++ = '.';
        for (int i = kept - 1; i >= 0; --i, part /= 10) p[i] = static_cast<char>('0' + part % 10);
        p += kept;
    }
    return static_cast<std::size_t>(p - out);
}

std::string decimal_text(long code, int fraction_bits) {
    char text[48];
    return std::string(text, write_decimal(code, decimal_format(fraction_bits), text));
}

}  // namespace normgen::trace
