#include "app/common/option.hpp"

namespace normgen::tb {

std::string IntegerOption::help_text() const {
    return std::string(help) + ", " + std::to_string(min) + ".." + std::to_string(max) + " (default " +
           std::to_string(fallback) + ")";
}

long long IntegerOption::read(const OptionValues& values) const { return values.integer(name, fallback, min, max); }

}  // namespace normgen::tb
