#include "sim/op10_capture.hpp"

#include <cmath>

namespace normgen::tb {

const char* to_string(Op10Outcome outcome) {
    switch (outcome) {
        case Op10Outcome::feedback: return "feedback";
        case Op10Outcome::pin_data: return "pin data";
        case Op10Outcome::indistinguishable: return "indistinguishable (feedback = pin data)";
        case Op10Outcome::neither: break;
    }
    return "neither input (corrupted)";
}

std::optional<double> Op10Capture::mux_skew_ns() const {
    if (!mux_change) return std::nullopt;
    // In resolution units (signed, exact), then ns: the skew is often a whole number of ns.
    const auto units = static_cast<long long>(mux_change->value()) - static_cast<long long>(edge_time.value());
    const double unit_ps = std::round(sc_core::sc_get_time_resolution().to_seconds() * 1e12);
    return static_cast<double>(units) * unit_ps / 1000.0;
}

}  // namespace normgen::tb
