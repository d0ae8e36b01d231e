#include <normgen/ref/vec3.hpp>

#include <cstdlib>
#include <vector>

#include <normgen/ref/input_error.hpp>

namespace normgen::ref {

Vec3 parse_vec3(const std::string& text, const std::string& option) {
    std::vector<double> parts;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = text.find(',', start);
        const std::string piece = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        const char* begin = piece.c_str();
        char* end = nullptr;
        const double value = std::strtod(begin, &end);  // underflow gives a tiny or zero component: fine
        if (piece.empty() || end == begin || *end != '\0')
            throw InputError(option + " must be X,Y,Z with three numbers, got '" + text + "'");
        if (!std::isfinite(value))  // overflow gives HUGE_VAL
            throw InputError(option + " components must be finite, got '" + text + "'");
        parts.push_back(value);
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    if (parts.size() != 3)
        throw InputError(option + " must have exactly 3 components, got " + std::to_string(parts.size()) + " in '" +
                         text + "'");
    return {parts[0], parts[1], parts[2]};
}

}  // namespace normgen::ref
