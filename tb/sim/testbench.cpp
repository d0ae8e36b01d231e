#include "testbench.hpp"

#include "device_trace.hpp"
#include "input_error.hpp"

namespace normgen::tb {

Testbench::Testbench(sc_core::sc_module_name name, const TestbenchOptions& o)
    : sc_module(name),
      options_(o),
      pin_16_x_n0("pin_16_x_n0"), pin_17_x_n1("pin_17_x_n1"), pin_18_y_n0("pin_18_y_n0"),
      pin_19_y_n1("pin_19_y_n1"), pin_20_z_n0("pin_20_z_n0"), pin_21_z_n1("pin_21_z_n1"),
      pin_22_cos("pin_22_cos"), pin_23_count("pin_23_count"),
      pin_24_x("pin_24_x"), pin_25_y("pin_25_y"), pin_26_z("pin_26_z"),
      pin_27_write_n0("pin_27_write_n0", true), pin_28_write_n1("pin_28_write_n1", true),
      pin_29_write_cos("pin_29_write_cos", true), pin_30_load_n("pin_30_load_n", true),
      pin_31_start_n("pin_31_start_n", true), pin_32_clock("pin_32_clock"), pin_33_reset_n("pin_33_reset_n", true),
      pin_34_valid("pin_34_valid"), pin_35_busy("pin_35_busy"),
      device_("device", o.config, o.delays),
      clock_("clock_32", o.clock_period),
      driver_("driver", o.clock_period, o.timing),
      monitor_("monitor"),
      checker_("handshake_checker"),
      protocol_checker_("protocol_checker", o.clock_period),
      scoreboard_(o.config, o.keep_records, o.keep_rows) {
    pin::BusIn* dev_buses[] = {&device_.pin_16_x_n0, &device_.pin_17_x_n1, &device_.pin_18_y_n0, &device_.pin_19_y_n1,
                               &device_.pin_20_z_n0, &device_.pin_21_z_n1, &device_.pin_22_cos, &device_.pin_23_count};
    pin::BusOut* drv_buses[] = {&driver_.pin_16_x_n0, &driver_.pin_17_x_n1, &driver_.pin_18_y_n0, &driver_.pin_19_y_n1,
                                &driver_.pin_20_z_n0, &driver_.pin_21_z_n1, &driver_.pin_22_cos, &driver_.pin_23_count};
    pin::Bus* buses[] = {&pin_16_x_n0, &pin_17_x_n1, &pin_18_y_n0, &pin_19_y_n1,
                         &pin_20_z_n0, &pin_21_z_n1, &pin_22_cos, &pin_23_count};
    for (int i = 0; i < 8; ++i) {
        (*dev_buses[i])(*buses[i]);
        (*drv_buses[i])(*buses[i]);
    }
    device_.pin_24_x(pin_24_x);
    device_.pin_25_y(pin_25_y);
    device_.pin_26_z(pin_26_z);
    monitor_.pin_24_x(pin_24_x);
    monitor_.pin_25_y(pin_25_y);
    monitor_.pin_26_z(pin_26_z);

    device_.pin_27_write_n0(pin_27_write_n0);
    device_.pin_28_write_n1(pin_28_write_n1);
    device_.pin_29_write_cos(pin_29_write_cos);
    device_.pin_30_load_n(pin_30_load_n);
    device_.pin_31_start_n(pin_31_start_n);
    device_.pin_32_clock(pin_32_clock);
    device_.pin_33_reset_n(pin_33_reset_n);
    device_.pin_34_valid(pin_34_valid);
    device_.pin_35_busy(pin_35_busy);
    driver_.pin_27_write_n0(pin_27_write_n0);
    driver_.pin_28_write_n1(pin_28_write_n1);
    driver_.pin_29_write_cos(pin_29_write_cos);
    driver_.pin_30_load_n(pin_30_load_n);
    driver_.pin_31_start_n(pin_31_start_n);
    driver_.pin_33_reset_n(pin_33_reset_n);
    driver_.pin_34_valid(pin_34_valid);
    driver_.pin_35_busy(pin_35_busy);
    clock_.clock(pin_32_clock);
    monitor_.pin_34_valid(pin_34_valid);
    checker_.pin_31_start_n(pin_31_start_n);
    checker_.pin_33_reset_n(pin_33_reset_n);
    checker_.pin_34_valid(pin_34_valid);
    checker_.pin_35_busy(pin_35_busy);
    protocol_checker_.pin_27_write_n0(pin_27_write_n0);
    protocol_checker_.pin_28_write_n1(pin_28_write_n1);
    protocol_checker_.pin_29_write_cos(pin_29_write_cos);
    protocol_checker_.pin_30_load_n(pin_30_load_n);
    protocol_checker_.pin_31_start_n(pin_31_start_n);
    protocol_checker_.pin_32_clock(pin_32_clock);
    protocol_checker_.pin_33_reset_n(pin_33_reset_n);
    protocol_checker_.pin_35_busy(pin_35_busy);

    driver_.set_clock(clock_);
    driver_.add_listener(scoreboard_);
    driver_.add_listener(checker_);
    monitor_.add_listener(scoreboard_);

    const pin::DevicePins pins{{&pin_16_x_n0, &pin_18_y_n0, &pin_20_z_n0},
                               {&pin_17_x_n1, &pin_19_y_n1, &pin_21_z_n1},
                               &pin_22_cos, &pin_23_count,
                               {&pin_24_x, &pin_25_y, &pin_26_z},
                               &pin_27_write_n0, &pin_28_write_n1, &pin_29_write_cos, &pin_30_load_n,
                               &pin_31_start_n, &pin_32_clock, &pin_33_reset_n, &pin_34_valid, &pin_35_busy};
    if (o.timing_checks)
        timing_checker_ = std::make_unique<TimingChecker>("timing_checker", device_, pins, *o.timing_checks, o.delays,
                                                          o.clock_period, checker_);
    if (!o.vcd_path.empty()) {
        std::string base = o.vcd_path;
        if (base.size() > 4 && base.compare(base.size() - 4, 4, ".vcd") == 0) base.resize(base.size() - 4);
        vcd_ = sc_core::sc_create_vcd_trace_file(base.c_str());
        if (!vcd_) throw InputError("--vcd: cannot write '" + o.vcd_path + "'");
        sc_core::sc_report_handler::set_actions("tracing timescale unit set", sc_core::SC_INFO,
                                                sc_core::SC_DO_NOTHING);
        vcd_->set_time_unit(1, sc_core::SC_PS);
        pin::trace_device(vcd_, device_, pins);
    }
}

Testbench::~Testbench() {
    if (vcd_) sc_core::sc_close_vcd_trace_file(vcd_);
}

void Testbench::add_line(const LineJob& job) {
    driver_.add_line(job);
    budget_cycles_ += job.expected_strobes + options_.timing.timeout_margin_cycles + 16;
    if (job.misuse == Misuse::clock_stopped) budget_cycles_ += job.stop_cycles;
}

void Testbench::start_of_simulation() {
    // Checker findings are counted and reported at the end; they must not abort the run.
    sc_core::sc_report_handler::set_actions(sc_core::SC_ERROR, sc_core::SC_DISPLAY | sc_core::SC_LOG);
    sc_core::sc_report_handler::set_actions("/OSCI/SystemC", sc_core::SC_INFO, sc_core::SC_DO_NOTHING);  // sc_stop()
}

RunResult Testbench::run() {
    const sc_core::sc_time per_line_loads = 12 * (options_.timing.pulse + options_.timing.hold + options_.timing.setup);
    const sc_core::sc_time budget =
        static_cast<double>(budget_cycles_) * options_.clock_period +
        static_cast<double>(budget_cycles_) * per_line_loads / 16.0;
    sc_core::sc_start(budget);
    RunResult r;
    r.finished = driver_.finished();
    r.end_time = sc_core::sc_time_stamp();
    r.errors = driver_.errors().count() + checker_.errors().count() + protocol_checker_.errors().count() +
               scoreboard_.errors().count();
    if (timing_checker_) {
        timing_checker_->finish();
        r.errors += timing_checker_->errors().count();
    }
    if (!r.finished) {
        SC_REPORT_ERROR("normgen/testbench", "simulation time budget spent before the driver finished every line");
        ++r.errors;
    }
    return r;
}

}  // namespace normgen::tb
