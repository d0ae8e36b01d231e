#include "fig5_driver.hpp"

Fig5Driver::Fig5Driver(sc_core::sc_module_name name, std::vector<normgen::ref::LineSetup> lines)
    : sc_module(name), lines_(std::move(lines)) {
    sc_core::sc_spawn([this] { run(); }, "run");
    sc_core::sc_spawn_options on_strobe;
    on_strobe.spawn_method();
    on_strobe.dont_initialize();
    on_strobe.set_sensitivity(&pin_34_valid.pos());
    sc_core::sc_spawn([this] { on_pin_34(); }, "on_pin_34", &on_strobe);
}

void Fig5Driver::low_pulse(sc_core::sc_out<bool>& pin) {
    pin.write(false);
    wait(step_ns, sc_core::SC_NS);
    pin.write(true);
    wait(step_ns, sc_core::SC_NS);
}

void Fig5Driver::on_pin_34() {
    if (!received_.empty()) received_.back().push_back({pin_24_x.read(), pin_25_y.read(), pin_26_z.read()});
}

void Fig5Driver::run() {
    for (sc_core::sc_out<bool>* control :
         {&pin_27_write_n0, &pin_28_write_n1, &pin_29_write_cos, &pin_30_load_n, &pin_31_start_n, &pin_33_reset_n})
        control->write(true);  // the active-low controls rest high
    wait(step_ns, sc_core::SC_NS);
    low_pulse(pin_33_reset_n);
    for (const normgen::ref::LineSetup& line : lines_) {
        pin_16_x_n0.write(line.n0[0]), pin_18_y_n0.write(line.n0[1]), pin_20_z_n0.write(line.n0[2]);
        pin_17_x_n1.write(line.n1[0]), pin_19_y_n1.write(line.n1[1]), pin_21_z_n1.write(line.n1[2]);
        pin_22_cos.write(line.cos_code);
        pin_23_count.write(line.counter);
        wait(step_ns, sc_core::SC_NS);
        for (sc_core::sc_out<bool>* load : {&pin_27_write_n0, &pin_28_write_n1, &pin_29_write_cos, &pin_30_load_n})
            low_pulse(*load);
        received_.emplace_back();
        low_pulse(pin_31_start_n);
        if (!pin_35_busy.read()) wait(pin_35_busy.posedge_event());
        wait(pin_35_busy.negedge_event());
        wait(step_ns, sc_core::SC_NS);
    }
    sc_core::sc_stop();
}
