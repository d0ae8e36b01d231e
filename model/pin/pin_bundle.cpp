#include <normgen/pin/pin_bundle.hpp>

#include <stdexcept>
#include <string>

namespace normgen::pin {

PinBundle::PinBundle(const std::string& prefix) : prefix_(prefix) {}

namespace {
template <typename T>
bool bind_port(sc_core::sc_object& port, Net<T>& net) {
    if (auto* in = dynamic_cast<sc_core::sc_in<T>*>(&port)) return in->bind(net), true;
    if (auto* out = dynamic_cast<sc_core::sc_out<T>*>(&port)) return out->bind(net), true;
    return false;
}
}  // namespace

int PinBundle::bind(sc_core::sc_module& user) {
    int bound = 0;
    for (sc_core::sc_object* child : user.get_child_objects()) {
        if (!dynamic_cast<sc_core::sc_port_base*>(child)) continue;
        const std::string name = child->basename();
        if (name.rfind("pin_", 0) != 0) continue;
        bool known = false, done = false;
#define NORMGEN_BIND(pin, carries, driven_by, idle) \
    if (!known && name == #pin) known = true, done = bind_port(*child, pin);
        NORMGEN_PINS(NORMGEN_BIND)
#undef NORMGEN_BIND
        if (!known) throw std::logic_error(std::string(child->name()) + " is named as no pin of the device");
        if (!done) throw std::logic_error(std::string(child->name()) + " is not a port of its pin's type");
        ++bound;
    }
    return bound;
}

}  // namespace normgen::pin
