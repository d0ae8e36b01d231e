#include "pin_bundle.hpp"

#include <stdexcept>
#include <string>

namespace normgen::pin {

DevicePorts::DevicePorts()
    : pin_16_x_n0("pin_16_x_n0"), pin_17_x_n1("pin_17_x_n1"), pin_18_y_n0("pin_18_y_n0"),
      pin_19_y_n1("pin_19_y_n1"), pin_20_z_n0("pin_20_z_n0"), pin_21_z_n1("pin_21_z_n1"),
      pin_22_cos("pin_22_cos"), pin_23_count("pin_23_count"),
      pin_24_x("pin_24_x"), pin_25_y("pin_25_y"), pin_26_z("pin_26_z"),
      pin_27_write_n0("pin_27_write_n0"), pin_28_write_n1("pin_28_write_n1"),
      pin_29_write_cos("pin_29_write_cos"), pin_30_load_n("pin_30_load_n"),
      pin_31_start_n("pin_31_start_n"), pin_32_clock("pin_32_clock"), pin_33_reset_n("pin_33_reset_n"),
      pin_34_valid("pin_34_valid"), pin_35_busy("pin_35_busy") {}

PinBundle::PinBundle()
    : pin_16_x_n0("pin_16_x_n0"), pin_17_x_n1("pin_17_x_n1"), pin_18_y_n0("pin_18_y_n0"),
      pin_19_y_n1("pin_19_y_n1"), pin_20_z_n0("pin_20_z_n0"), pin_21_z_n1("pin_21_z_n1"),
      pin_22_cos("pin_22_cos"), pin_23_count("pin_23_count"),
      pin_24_x("pin_24_x"), pin_25_y("pin_25_y"), pin_26_z("pin_26_z"),
      pin_27_write_n0("pin_27_write_n0", true), pin_28_write_n1("pin_28_write_n1", true),
      pin_29_write_cos("pin_29_write_cos", true), pin_30_load_n("pin_30_load_n", true),
      pin_31_start_n("pin_31_start_n", true), pin_32_clock("pin_32_clock"), pin_33_reset_n("pin_33_reset_n", true),
      pin_34_valid("pin_34_valid"), pin_35_busy("pin_35_busy") {}

namespace {
template <typename In, typename Out, typename NetT>
bool bind_port(sc_core::sc_object& port, NetT& net) {
    if (auto* in = dynamic_cast<In*>(&port)) return in->bind(net), true;
    if (auto* out = dynamic_cast<Out*>(&port)) return out->bind(net), true;
    return false;
}
}  // namespace

int PinBundle::bind(sc_core::sc_module& user) {
    Bus* const buses[] = {&pin_16_x_n0, &pin_17_x_n1, &pin_18_y_n0, &pin_19_y_n1, &pin_20_z_n0, &pin_21_z_n1,
                          &pin_22_cos,  &pin_23_count, &pin_24_x,    &pin_25_y,    &pin_26_z};
    Wire* const wires[] = {&pin_27_write_n0, &pin_28_write_n1, &pin_29_write_cos, &pin_30_load_n, &pin_31_start_n,
                           &pin_32_clock,    &pin_33_reset_n,  &pin_34_valid,     &pin_35_busy};
    int bound = 0;
    for (sc_core::sc_object* child : user.get_child_objects()) {
        if (!dynamic_cast<sc_core::sc_port_base*>(child)) continue;
        const std::string name = child->basename();
        if (name.rfind("pin_", 0) != 0) continue;
        bool done = false, known = false;
        for (Bus* b : buses)
            if (name == b->basename()) known = true, done = bind_port<BusIn, BusOut>(*child, *b);
        for (Wire* w : wires)
            if (name == w->basename()) known = true, done = bind_port<WireIn, WireOut>(*child, *w);
        if (known && !done) throw std::logic_error(std::string(child->name()) + " is not a port of its pin's type");
        bound += done;
    }
    return bound;
}

DevicePins PinBundle::signals() const {
    return {{&pin_16_x_n0, &pin_18_y_n0, &pin_20_z_n0},
            {&pin_17_x_n1, &pin_19_y_n1, &pin_21_z_n1},
            &pin_22_cos, &pin_23_count,
            {&pin_24_x, &pin_25_y, &pin_26_z},
            &pin_27_write_n0, &pin_28_write_n1, &pin_29_write_cos, &pin_30_load_n,
            &pin_31_start_n, &pin_32_clock, &pin_33_reset_n, &pin_34_valid, &pin_35_busy};
}

}  // namespace normgen::pin
