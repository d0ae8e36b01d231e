#include "lock_step.hpp"

namespace normgen::test {

PinTrace::PinTrace(sc_core::sc_module_name name)
    : sc_module(name), valid("valid"), busy("busy"), x("x"), y("y"), z("z") {
    SC_METHOD(on_valid);
    sensitive << valid;
    dont_initialize();
    SC_METHOD(on_busy);
    sensitive << busy;
    dont_initialize();
}

void PinTrace::on_valid() {
    std::string e = sc_core::sc_time_stamp().to_string() + (valid.read() ? " 34 rises" : " 34 falls");
    if (valid.read()) e += " " + std::to_string(x.read()) + " " + std::to_string(y.read()) + " " + std::to_string(z.read());
    events.push_back(e);
}

void PinTrace::on_busy() {
    events.push_back(sc_core::sc_time_stamp().to_string() + (busy.read() ? " 35 rises" : " 35 falls"));
}

namespace {
std::unique_ptr<tb::Testbench> pin_bench(const DeviceConfig& config, const std::vector<tb::LineJob>& jobs) {
    tb::TestbenchOptions options;
    options.config = config;
    options.keep_records = false;
    options.timing_checks = tb::TimingLimits{};
    auto bench = std::make_unique<tb::Testbench>("tb", options);
    for (const auto& job : jobs) bench->add_line(job);
    return bench;
}
}  // namespace

LockStep::LockStep(const DeviceConfig& pin_config, const DeviceConfig& rtl_config, const std::vector<tb::LineJob>& jobs)
    : bench(pin_bench(pin_config, jobs)), rtl("rtl_device", rtl_config), rtl_x("rtl_pin_24_x"), rtl_y("rtl_pin_25_y"),
      rtl_z("rtl_pin_26_z"), rtl_valid("rtl_pin_34_valid"), rtl_busy("rtl_pin_35_busy"), pin_trace("pin_trace"),
      rtl_trace("rtl_trace") {
    const pin::PinBundle& p = bench->pins();
    rtl.pin_16_x_n0(p.pin_16_x_n0);
    rtl.pin_17_x_n1(p.pin_17_x_n1);
    rtl.pin_18_y_n0(p.pin_18_y_n0);
    rtl.pin_19_y_n1(p.pin_19_y_n1);
    rtl.pin_20_z_n0(p.pin_20_z_n0);
    rtl.pin_21_z_n1(p.pin_21_z_n1);
    rtl.pin_22_cos(p.pin_22_cos);
    rtl.pin_23_count(p.pin_23_count);
    rtl.pin_27_write_n0(p.pin_27_write_n0);
    rtl.pin_28_write_n1(p.pin_28_write_n1);
    rtl.pin_29_write_cos(p.pin_29_write_cos);
    rtl.pin_30_load_n(p.pin_30_load_n);
    rtl.pin_31_start_n(p.pin_31_start_n);
    rtl.pin_32_clock(p.pin_32_clock);
    rtl.pin_33_reset_n(p.pin_33_reset_n);
    rtl.pin_24_x(rtl_x);
    rtl.pin_25_y(rtl_y);
    rtl.pin_26_z(rtl_z);
    rtl.pin_34_valid(rtl_valid);
    rtl.pin_35_busy(rtl_busy);
    pin_trace.valid(p.pin_34_valid);
    pin_trace.busy(p.pin_35_busy);
    pin_trace.x(p.pin_24_x);
    pin_trace.y(p.pin_25_y);
    pin_trace.z(p.pin_26_z);
    rtl_trace.valid(rtl_valid);
    rtl_trace.busy(rtl_busy);
    rtl_trace.x(rtl_x);
    rtl_trace.y(rtl_y);
    rtl_trace.z(rtl_z);
    result = bench->run();
}

std::string first_difference(const std::vector<std::string>& pin, const std::vector<std::string>& rtl) {
    for (std::size_t i = 0; i < std::max(pin.size(), rtl.size()); ++i) {
        const std::string a = i < pin.size() ? pin[i] : "(none)", b = i < rtl.size() ? rtl[i] : "(none)";
        if (a != b) return "event " + std::to_string(i) + ": pin '" + a + "', rtl '" + b + "'";
    }
    return "";
}

}  // namespace normgen::test
