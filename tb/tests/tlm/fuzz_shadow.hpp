#pragma once
// What a correct target's input registers read back, kept from the accepted writes.
#include <array>
#include <cstdint>

#include <normgen/ref/device_config.hpp>
#include <normgen/ref/fixed_point.hpp>
#include "tests/tlm/fuzz_payload.hpp"

namespace normgen::fuzz {

struct Shadow {
    explicit Shadow(const DeviceConfig& c) : config(c) {}
    DeviceConfig config;
    std::array<std::uint64_t, 3> n0{}, n1{};
    std::uint64_t cos = 0;
    std::uint32_t count = 0;

    void write(std::uint64_t a, std::uint32_t v) {
        const unsigned shift = (a / 4) % 2 ? 32 : 0;
        auto set = [&](std::uint64_t& r) {
            r = (r & ~(std::uint64_t{0xFFFFFFFF} << shift)) | std::uint64_t{v} << shift;
        };
        if (a >= reg::n0_base && a < reg::n1_base) set(n0[(a - reg::n0_base) / 8]);
        if (a >= reg::n1_base && a < reg::cos_lo) set(n1[(a - reg::n1_base) / 8]);
        if (a == reg::cos_lo || a == reg::cos_hi) set(cos);
        if (a == reg::count) count = v;
    }
    std::uint32_t read(std::uint64_t a) const {
        const unsigned shift = (a / 4) % 2 ? 32 : 0;
        const int w = config.arith.width;
        auto code = [&](std::uint64_t raw) {
            return static_cast<std::uint32_t>(static_cast<std::uint64_t>(ref::from_raw(raw, w)) >> shift);
        };
        if (a >= reg::n0_base && a < reg::n1_base) return code(n0[(a - reg::n0_base) / 8]);
        if (a >= reg::n1_base && a < reg::cos_lo) return code(n1[(a - reg::n1_base) / 8]);
        if (a == reg::cos_lo || a == reg::cos_hi)
            return static_cast<std::uint32_t>((cos & ref::low_mask(config.arith.cos_width)) >> shift);
        return static_cast<std::uint32_t>(count & ref::low_mask(config.counter_width));
    }
};

}  // namespace normgen::fuzz
