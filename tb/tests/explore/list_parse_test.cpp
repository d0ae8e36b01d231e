// The grid-list syntax: items, ranges, steps and every way to get it wrong.
#include <gtest/gtest.h>

#include <normgen/ref/input_error.hpp>
#include <normgen/explore/list_parse.hpp>

using namespace normgen;
using namespace normgen::explore;

namespace {
// The InputError message of `f`, or "" if it did not throw one.
template <typename F>
std::string error_of(F f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}
}  // namespace

TEST(ListParse, ItemsRangesAndSteps) {
    EXPECT_EQ(parse_int_list("8,10,12..15", "--widths", 6, 48), (std::vector<long long>{8, 10, 12, 13, 14, 15}));
    EXPECT_EQ(parse_int_list("6..12:3", "--widths", 6, 48), (std::vector<long long>{6, 9, 12}));
    EXPECT_EQ(parse_int_list("7..8:5", "--widths", 6, 48), (std::vector<long long>{7}));
    EXPECT_EQ(parse_real_list("1,10.5,179.9", "--psi-deg", 0, 179.9), (std::vector<double>{1, 10.5, 179.9}));
}

TEST(ListParse, ErrorsNameTheOptionAndTheRange) {
    const auto ints = [](const char* text) { return error_of([&] { parse_int_list(text, "--widths", 6, 48); }); };
    EXPECT_EQ(ints("5"), "--widths must list integers in [6, 48], got 5");
    EXPECT_EQ(ints("8,x"), "--widths must list integers in [6, 48], got 'x'");
    EXPECT_EQ(ints("8,,10"), "--widths has an empty item in '8,,10'");
    EXPECT_EQ(ints(""), "--widths has an empty item in ''");
    EXPECT_EQ(ints("12..10"), "--widths: the range '12..10' is empty (start after end)");
    EXPECT_EQ(ints("8..12:0"), "--widths: the step of '8..12:0' must be at least 1");
    EXPECT_EQ(ints("8..49"), "--widths must list integers in [6, 48], got '8..49'");
    EXPECT_EQ(ints("8,8..10"), "--widths lists 8 twice");
    EXPECT_EQ(error_of([] { parse_int_list("1..100000000", "--pixels", 3, 1LL << 40); }),
              "--pixels must list integers in [3, 1099511627776], got '1..100000000'");
    EXPECT_EQ(error_of([] { parse_int_list("3..100000003", "--pixels", 3, 1LL << 40); }),
              "--pixels: the range '3..100000003' has more than 100000 items");
    const auto reals = [](const char* text) { return error_of([&] { parse_real_list(text, "--psi-deg", 0, 179.9); }); };
    EXPECT_EQ(reals("180"), "--psi-deg must list numbers in [0, 179.9], got '180'");
    EXPECT_EQ(reals("nan"), "--psi-deg must list numbers in [0, 179.9], got 'nan'");
    EXPECT_EQ(reals("1,1.0"), "--psi-deg lists 1 twice");
}
