// write_line_setup: the input registers of docs/tlm.md's map, each code as its LO/HI pair, in
// the order N(0) X..Z, N(1) X..Z (per axis), COS, COUNT.
#include <gtest/gtest.h>

#include <utility>
#include <vector>

#include <normgen/tlm/line_setup_writes.hpp>

using namespace normgen;

TEST(LineSetupWrites, EveryInputRegisterOnceAsTheMapSays) {
    ref::LineSetup s;
    s.n0 = {-1, (ref::code_t{1} << 46) - 3, -(ref::code_t{1} << 47)};
    s.n1 = {5, -(ref::code_t{1} << 33) - 7, 0x123456789ALL};
    s.cos_code = (ref::code_t{1} << 48) - 1;
    s.counter = 1021;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> writes;
    tlm_model::write_line_setup(s,
                                [&](std::uint32_t offset, std::uint32_t value) { writes.emplace_back(offset, value); });

    auto pair = [](std::uint32_t lo_offset, long long code) {
        const unsigned long long bits = static_cast<unsigned long long>(code);  // two's complement, 64 bits
        return std::vector<std::pair<std::uint32_t, std::uint32_t>>{
            {lo_offset, static_cast<std::uint32_t>(bits & 0xFFFFFFFFu)},
            {lo_offset + 4, static_cast<std::uint32_t>(bits >> 32)}};
    };
    std::vector<std::pair<std::uint32_t, std::uint32_t>> expected;
    for (int axis = 0; axis < 3; ++axis) {
        for (const auto& w : pair(0x20 + 8 * axis, s.n0[axis])) expected.push_back(w);  // N0_X/Y/Z_LO/HI
        for (const auto& w : pair(0x38 + 8 * axis, s.n1[axis])) expected.push_back(w);  // N1_X/Y/Z_LO/HI
    }
    for (const auto& w : pair(0x50, s.cos_code)) expected.push_back(w);  // COS_LO/HI
    expected.emplace_back(0x58, 1021u);                                   // COUNT
    EXPECT_EQ(writes, expected);
    EXPECT_EQ(writes[1].second, 0xFFFFFFFFu);  // N0_X_HI of -1: the sign reaches the HI word
}
