#pragma once
// Integers from text for a request's fields: "misuse_after must be an integer in [0, 13], got 14
// (the line has 14 strobes)", a FieldError naming `field`; and reals as text for CSV header keys.
#include <string>

namespace normgen::tb {

// `why`, if given, follows the message in parentheses: where a bound comes from.
long long parse_integer(const std::string& field, const std::string& text, long long min, long long max,
                        const std::string& why = "");

// `value` as a stream writes it by default (6 significant digits): a header key's value.
std::string real_text(double value);

}  // namespace normgen::tb
