#include "app/render/simulated_spans.hpp"

#include <stdexcept>

#include <normgen/ref/line_setup.hpp>
#include <normgen/ref/reference_line.hpp>

namespace normgen::tb {

SimulatedSpans::SimulatedSpans(const render::SpanDevice& reference, const DeviceConfig& config, TlmTarget target)
    : reference_(reference), config_(config), target_(target) {}

void SimulatedSpans::run(ref::Vec3 na, ref::Vec3 nb, long long n, render::SpanNormals& out) const {
    reference_.run(na, nb, n, out);  // exact normals, and the short spans' set-up normals
    if (n < 3) return;
    if (lines_.empty()) {
        spans_.push_back({na, nb, n});
        return;
    }
    const Span& expected = spans_.at(next_);
    if (expected.n != n || ref::norm(expected.na - na) != 0 || ref::norm(expected.nb - nb) != 0)
        throw std::logic_error("the second rasterisation pass met a different span");
    const auto& codes = lines_[next_++];
    for (long long t = 0; t < n; ++t) out.device[t] = ref::decode_normal(codes[t], config_.arith);
}

void SimulatedSpans::simulate() {
    TlmBenchOptions options;
    options.config = config_;
    TlmBench bench("render", options, {TlmRun(target_)});
    std::vector<ref::LineSetup> setups;
    for (const Span& s : spans_) {
        setups.push_back(ref::setup_line(s.na, s.nb, s.n, config_));
        bench.add_line({setups.back(), {}, {}, {}, {}});
    }
    if (!bench.run()) throw std::runtime_error("the SystemC simulation of the spans did not finish in its time budget");
    const auto& outcomes = bench.initiator(0).outcomes();
    if (outcomes.size() != setups.size())
        throw std::runtime_error("the SystemC model returned a different number of lines");
    for (std::size_t i = 0; i < setups.size(); ++i) {
        std::vector<std::array<ref::code_t, 3>> codes = {setups[i].n0, setups[i].n1};
        for (const auto& normal : outcomes[i].normals) codes.push_back(normal.entry.code);
        if (static_cast<long long>(codes.size()) != setups[i].pixels)
            throw std::runtime_error("the SystemC model strobed " + std::to_string(codes.size() - 2) +
                                     " normals for a " + std::to_string(setups[i].pixels) + "-pixel span");
        lines_.push_back(std::move(codes));
    }
}

}  // namespace normgen::tb
