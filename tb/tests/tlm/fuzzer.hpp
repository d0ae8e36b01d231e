#pragma once
// The fuzzing initiator: random transactions against the TLM model or the pin transactor, each
// response checked against the register map, the canary and the shadow registers, then a clean
// line against the reference (docs/robustness.md).
#include <tlm>

#include <array>
#include <cstdint>

#include <normgen/ref/device_config.hpp>

namespace normgen::fuzz {

struct FuzzOptions {
    DeviceConfig config;
    std::uint64_t fifo_depth = 0;
    long long transactions = 10000;
    std::uint64_t seed = 1;
    bool pin_transactor = false;
};

struct FuzzTally {
    long long transactions = 0, ok = 0, debug = 0, starts = 0, generic_starts = 0, resets = 0;
    long long bursts = 0, burst_underflows = 0;  // RESULT_BLOCK reads: delivered, and refused for want of normals
    std::array<long long, 7> by_status{};  // by index_of()
};

// TLM_OK_RESPONSE (1) .. TLM_BYTE_ENABLE_ERROR_RESPONSE (-5) to 0 .. 6.
inline std::size_t index_of(tlm::tlm_response_status s) { return static_cast<std::size_t>(1 - static_cast<int>(s)); }

// Elaborates and runs the fuzzer against a fresh target; once per process.
FuzzTally run_fuzzer(const FuzzOptions& options);

}  // namespace normgen::fuzz
