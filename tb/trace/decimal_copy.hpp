#pragma once
// The decimal copy of a fixed-point code that the VCD carries beside the code: code / 2^f rounded
// to the fewest decimals that still tell adjacent codes apart, so a viewer prints it short
// (0.3919079 at f = 22) where GTKWave's own fixed-point display prints every digit of a double.
#include <cstddef>
#include <string>

namespace normgen::trace {

// The fewest decimals d with 10^-d < 2^-f, i.e. ceil(f log10 2): rounding to d decimals is then
// one-to-one on codes and code = round(copy * 2^f). f in 0..63.
int decimal_digits(int fraction_bits);

// How codes with f fraction bits are written: d = decimal_digits(f) and 10^d.
struct DecimalFormat {
    int fraction = 0, digits = 0;
    unsigned long long scale = 1;
};
DecimalFormat decimal_format(int fraction_bits);

// code / 2^f rounded to d decimals (half-way, possible only at f = 2, away from zero), trailing
// zeros dropped: "0.3919079", "-0.5", "1"; exact for any code. Not SystemC's %.16g of the double,
// which prints 0.9996892 as 0.9996891999999999: up to 15 significant digits (f <= 46 with one
// integer digit) this decimal is the shortest text of its double, which is what GTKWave prints.
// Writes at most 42 characters into `out` and returns how many.
std::size_t write_decimal(long code, const DecimalFormat& format, char* out);
std::string decimal_text(long code, int fraction_bits);

}  // namespace normgen::trace
