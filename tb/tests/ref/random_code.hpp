#pragma once
// Register codes for the step tests: the range's two ends a quarter of the time each (where
// wraps happen), uniform otherwise.
#include <random>

#include <normgen/ref/fixed_point.hpp>

namespace normgen::test {

inline ref::code_t random_code(std::mt19937_64& rng, ref::code_t lo, ref::code_t hi) {
    switch (rng() % 4) {
        case 0: return lo;
        case 1: return hi;
        default: return std::uniform_int_distribution<ref::code_t>(lo, hi)(rng);
    }
}

}  // namespace normgen::test
