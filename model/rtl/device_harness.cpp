#include "device_harness.hpp"

#include <stdexcept>

namespace normgen::rtl {

namespace {
template <typename Port, typename Net>
bool bind_to_new(sc_core::sc_object& object, std::vector<std::unique_ptr<Net>>& nets) {
    auto* port = dynamic_cast<Port*>(&object);
    if (!port) return false;
    nets.push_back(std::make_unique<Net>(port->basename()));
    port->bind(*nets.back());
    return true;
}
}  // namespace

DeviceHarness::DeviceHarness(sc_core::sc_module_name name, const DeviceConfig& config)
    : sc_module(name), device_("device", config) {
    for (sc_core::sc_object* child : device_.get_child_objects()) {
        if (!dynamic_cast<sc_core::sc_port_base*>(child)) continue;
        if (!bind_to_new<pin::BusIn>(*child, buses_) && !bind_to_new<pin::BusOut>(*child, buses_) &&
            !bind_to_new<pin::WireIn>(*child, wires_) && !bind_to_new<pin::WireOut>(*child, wires_))
            throw std::logic_error(std::string("pin of unknown type: ") + child->name());
    }
}

}  // namespace normgen::rtl
