#pragma once
// One configuration and line length a bound test runs on, and its readable TEST_P name.
#include <gtest/gtest.h>

#include <cctype>
#include <string>

#include <normgen/ref/device_config.hpp>

namespace normgen::explore::test {

struct BoundCase {
    const char* form;
    int width, cos_width;
    ref::Rounding rounding;
    int carry_in;
    long long pixels;

    ref::ArithConfig arith() const {
        ref::ArithConfig a;
        a.width = width, a.cos_width = cos_width, a.rounding = rounding, a.carry_in = carry_in;
        return a;
    }
};

inline std::string case_name(const testing::TestParamInfo<BoundCase>& info) {
    std::string name = info.param.form;
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return name + "_W" + std::to_string(info.param.width) + "_C" + std::to_string(info.param.cos_width) + "_" +
           ref::to_string(info.param.rounding) + "_cin" + std::to_string(info.param.carry_in) + "_n" +
           std::to_string(info.param.pixels);
}

}  // namespace normgen::explore::test
