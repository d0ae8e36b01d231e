#include "sim/pin_sequence.hpp"

namespace normgen::tb {

void low_pulse(pin::WireOut& pin, const DriverTiming& timing) {
    pin.write(false);
    sc_core::wait(timing.pulse);
    pin.write(true);
    sc_core::wait(timing.hold);
}

void put_line_data(pin::DriverPorts& pins, const ref::LineSetup& line) {
    pin::BusOut* const n0[3] = {&pins.pin_16_x_n0, &pins.pin_18_y_n0, &pins.pin_20_z_n0};
    pin::BusOut* const n1[3] = {&pins.pin_17_x_n1, &pins.pin_19_y_n1, &pins.pin_21_z_n1};
    for (int i = 0; i < 3; ++i) {
        n0[i]->write(line.n0[i]);
        n1[i]->write(line.n1[i]);
    }
    pins.pin_22_cos.write(line.cos_code);
    pins.pin_23_count.write(static_cast<pin::bus_t>(line.counter));
}

void load_line(pin::DriverPorts& pins, const ref::LineSetup& line, const DriverTiming& timing) {
    put_line_data(pins, line);
    sc_core::wait(timing.setup);
    for (pin::WireOut* strobe :
         {&pins.pin_27_write_n0, &pins.pin_28_write_n1, &pins.pin_29_write_cos, &pins.pin_30_load_n})
        low_pulse(*strobe, timing);
}

}  // namespace normgen::tb
