#pragma once
// Text a user gave (a newline in a file name), shown on one line with its control characters
// escaped, so it cannot split or forge a message.
#include <cstdio>
#include <string>

namespace normgen::output {

inline std::string one_line(const std::string& text) {
    std::string out;
    for (const char c : text) {
        const auto u = static_cast<unsigned char>(c);
        if (c == '\n') out += "\\n";
        else if (c == '\r') out += "\\r";
        else if (c == '\t') out += "\\t";
        else if (u < 0x20 || u == 0x7f) {
            char hex[5];
            std::snprintf(hex, sizeof hex, "\\x%02x", u);
            out += hex;
        } else out += c;
    }
    return out;
}

}  // namespace normgen::output
