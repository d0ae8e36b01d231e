#include <normgen/render/span_device.hpp>

#include <stdexcept>

#include <normgen/ref/reference_line.hpp>

namespace normgen::render {

namespace {
constexpr double unused_threshold_shade8 = 0.5;  // LineMetrics wants one; the renderer keeps its own errors
}

SpanDevice::SpanDevice(std::unique_ptr<explore::Form> form, const ref::ArithConfig& arith)
    : form_(std::move(form)), arith_(arith) {
    arith_.validate();
}

void SpanDevice::run(ref::Vec3 na, ref::Vec3 nb, long long n, SpanNormals& out) const {
    out.exact.clear();
    out.device.clear();
    if (n < 3) {
        for (const ref::Vec3 v : {na, nb}) {
            if (static_cast<long long>(out.exact.size()) == n) break;
            out.exact.push_back(v);
            out.device.push_back(ref::decode_normal(explore::quantize_normal(v, arith_), arith_));
        }
        return;
    }
    const ref::LineSetup setup = explore::patent_setup(na, nb, n, arith_);
    const explore::IdealLine ideal(setup);
    std::vector<explore::PixelTrace> trace;
    trace.reserve(static_cast<std::size_t>(n));
    explore::LineMetrics metrics(ideal, arith_.frac_bits(), unused_threshold_shade8, &trace);
    form_->run({setup, ideal}, arith_, metrics);
    if (static_cast<long long>(trace.size()) != n)
        throw std::logic_error("form " + form_->name() + " gave a short line");
    for (long long t = 0; t < n; ++t) {
        out.exact.push_back(ideal.vec(t));
        out.device.push_back(ref::decode_normal(trace[static_cast<std::size_t>(t)].code, arith_));
    }
}

}  // namespace normgen::render
