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

DriverPorts::DriverPorts()
    : pin_16_x_n0("pin_16_x_n0"), pin_17_x_n1("pin_17_x_n1"), pin_18_y_n0("pin_18_y_n0"),
      pin_19_y_n1("pin_19_y_n1"), pin_20_z_n0("pin_20_z_n0"), pin_21_z_n1("pin_21_z_n1"),
      pin_22_cos("pin_22_cos"), pin_23_count("pin_23_count"),
      pin_27_write_n0("pin_27_write_n0"), pin_28_write_n1("pin_28_write_n1"),
      pin_29_write_cos("pin_29_write_cos"), pin_30_load_n("pin_30_load_n"),
      pin_31_start_n("pin_31_start_n"), pin_33_reset_n("pin_33_reset_n") {}

PinBundle::PinBundle(const std::string& prefix)
    : pin_16_x_n0((prefix + "pin_16_x_n0").c_str()), pin_17_x_n1((prefix + "pin_17_x_n1").c_str()),
      pin_18_y_n0((prefix + "pin_18_y_n0").c_str()), pin_19_y_n1((prefix + "pin_19_y_n1").c_str()),
      pin_20_z_n0((prefix + "pin_20_z_n0").c_str()), pin_21_z_n1((prefix + "pin_21_z_n1").c_str()),
      pin_22_cos((prefix + "pin_22_cos").c_str()), pin_23_count((prefix + "pin_23_count").c_str()),
      pin_24_x((prefix + "pin_24_x").c_str()), pin_25_y((prefix + "pin_25_y").c_str()),
      pin_26_z((prefix + "pin_26_z").c_str()),
      pin_27_write_n0((prefix + "pin_27_write_n0").c_str(), true),
      pin_28_write_n1((prefix + "pin_28_write_n1").c_str(), true),
      pin_29_write_cos((prefix + "pin_29_write_cos").c_str(), true),
      pin_30_load_n((prefix + "pin_30_load_n").c_str(), true), pin_31_start_n((prefix + "pin_31_start_n").c_str(), true),
      pin_32_clock((prefix + "pin_32_clock").c_str()), pin_33_reset_n((prefix + "pin_33_reset_n").c_str(), true),
      pin_34_valid((prefix + "pin_34_valid").c_str()), pin_35_busy((prefix + "pin_35_busy").c_str()),
      prefix_(prefix) {}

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
            if (prefix_ + name == b->basename()) known = true, done = bind_port<BusIn, BusOut>(*child, *b);
        for (Wire* w : wires)
            if (prefix_ + name == w->basename()) known = true, done = bind_port<WireIn, WireOut>(*child, *w);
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
