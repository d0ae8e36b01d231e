#pragma once
// Samples pins 24-26 at every rising edge of pin 34 and hands the normal to its listeners.
#include <vector>

#include "sim/line_job.hpp"
#include <normgen/pin/pin_bundle.hpp>

namespace normgen::tb {

// Reads 24-26 and 34 of its pin::ObserverPorts.
class StrobeMonitor : public sc_core::sc_module, public pin::ObserverPorts {
public:
    explicit StrobeMonitor(sc_core::sc_module_name name);
    void add_listener(StrobeListener& listener) { listeners_.push_back(&listener); }
    long long strobes() const { return strobes_; }

private:
    void sample();
    std::vector<StrobeListener*> listeners_;
    long long strobes_ = 0;
};

}  // namespace normgen::tb
