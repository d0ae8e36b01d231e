#pragma once
// `normgen render --model pin|tlm`: the spans of a render through the SystemC models, one span a
// line, in one elaboration. The rasteriser runs twice over the same scene: the first pass records
// every span (and draws with the reference arithmetic), simulate() sends the recorded spans
// through the TLM model or the pin-level model behind the TLM-to-pin transactor, and the second
// pass draws with the simulated normals, span by span in the same order.
#include <array>
#include <vector>

#include <normgen/ref/device_config.hpp>
#include <normgen/render/span_device.hpp>
#include "tlm/tlm_bench.hpp"

namespace normgen::tb {

class SimulatedSpans : public render::SpanSource {
public:
    SimulatedSpans(const render::SpanDevice& reference, const DeviceConfig& config, TlmTarget target);

    void run(ref::Vec3 na, ref::Vec3 nb, long long n, render::SpanNormals& out) const override;
    // Simulates the recorded spans; throws std::runtime_error if the simulation did not finish.
    void simulate();

private:
    struct Span {
        ref::Vec3 na, nb;
        long long n;
    };
    const render::SpanDevice& reference_;
    DeviceConfig config_;
    TlmTarget target_;
    mutable std::vector<Span> spans_;  // recorded by the first pass, checked by the second
    std::vector<std::vector<std::array<ref::code_t, 3>>> lines_;  // N(0) .. N(n-1) of each span
    mutable std::size_t next_ = 0;
};

}  // namespace normgen::tb
