#pragma once
// The scalar limit of sim_bench (docs/performance.md): the device's recurrence as the plainest 64-bit loop
// this machine runs, with run-time W, C, rounding and carry-in like the reference, written here
// without any project code, so that the native reference can be measured against it in the same
// run. Data in, codes out: the lines' loaded codes are copied in before the clock starts.
#include <array>
#include <cstdint>
#include <vector>

namespace normgen::bench {

struct PlainLine {
    std::array<std::int64_t, 3> n0{}, n1{};  // loaded N(0), N(1)
    std::int64_t cos_code = 0;
    long long strobes = 0;
};

struct PlainFormat {
    int width = 24, cos_width = 24;  // W, C with W + C <= 61 (the product fits 64 bits)
    bool nearest = true;
    int carry_in = 1;
};

// The cheap consumer every timed loop of the native and limit cases uses, so the compiler cannot
// drop the work and the consumer costs one add a normal: sum of the three codes, mixed.
inline std::uint64_t fold_codes(std::uint64_t sum, std::int64_t x, std::int64_t y, std::int64_t z) {
    return sum + (static_cast<std::uint64_t>(x) ^ (static_cast<std::uint64_t>(y) << 21) ^
                  (static_cast<std::uint64_t>(z) << 42));
}

struct PlainPass {
    long long normals = 0;
    std::uint64_t checksum = 0;  // fold_codes over every normal
    std::uint64_t digest = 0;    // order-sensitive FNV-1a-style digest (only when asked)
};

// One pass over every line. `with_digest` also takes the order-sensitive digest (the same one
// bench::NormalDigest takes), for the check, outside the timed loop.
PlainPass plain_pass(const std::vector<PlainLine>& lines, const PlainFormat& format, bool with_digest);

}  // namespace normgen::bench
