#pragma once
// The seeded lines every benchmark case runs: unit N_A, N_B drawn from a seeded generator (a
// quarter of them near-parallel, as the tests draw them), set up once for the device
// configuration, so the native, TLM and pin-level cases compute exactly the same normals.
#include <vector>

#include <normgen/ref/line_setup.hpp>

namespace normgen::bench {

std::vector<ref::LineSetup> seeded_lines(const DeviceConfig& config, long long lines, long long pixels,
                                         unsigned long long seed);

// Normals the device strobes for these lines (Variant::strobes_per_line of each).
long long expected_normals(const DeviceConfig& config, const std::vector<ref::LineSetup>& lines);

// Order-sensitive digest of normal codes, so two models can be shown to agree code for code.
class NormalDigest {
public:
    void add(const std::array<ref::code_t, 3>& code) {
        for (ref::code_t c : code) value_ = (value_ ^ static_cast<unsigned long long>(c)) * 1099511628211ULL;
    }
    unsigned long long value() const { return value_; }

private:
    unsigned long long value_ = 14695981039346656037ULL;
};

}  // namespace normgen::bench
