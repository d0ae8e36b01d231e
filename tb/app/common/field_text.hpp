#pragma once
// Integers and numbers from text for a request's fields: "misuse_after must be an integer in [0, 13], got 14
// (the line has 14 strobes)", a FieldError naming `field`; and reals as text for CSV header keys.
#include <string>

namespace normgen::tb {

// `why`, if given, follows the message in parentheses: where a bound comes from.
long long parse_integer(const std::string& field, const std::string& text, long long min, long long max,
                        const std::string& why = "");
// `value` if in [min, max], else parse_integer's FieldError for it.
long long integer_in_range(const std::string& field, long long value, long long min, long long max,
                           const std::string& why = "");

// A finite number in (min, max], or [min, max] with Lower::closed; otherwise the InputError
// "--clock-ns must be a number in (0, 1e+09], got 'nan'", the range as this check enforces it.
// Every floating option of every command goes through it (NaN compares false with any bound).
enum class Lower { open, closed };
double parse_number(const std::string& name, const std::string& text, double min, double max,
                    Lower lower = Lower::open);

// The shortest text that reads back as `value` ("0.003", "1e+20"): how a checked number is told.
std::string exact_text(double value);

// `value` as a stream writes it by default (6 significant digits): a header key's value.
std::string real_text(double value);

}  // namespace normgen::tb
