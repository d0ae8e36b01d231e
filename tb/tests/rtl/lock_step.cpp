#include "tests/rtl/lock_step.hpp"

#include <normgen/pin/process.hpp>

namespace normgen::test {

PinTrace::PinTrace(sc_core::sc_module_name name)
    : sc_module(name), valid("valid"), busy("busy"), x("x"), y("y"), z("z") {
    pin::spawn_method(*this, &PinTrace::on_valid, "on_valid", {valid}, pin::FirstRun::on_trigger);
    pin::spawn_method(*this, &PinTrace::on_busy, "on_busy", {busy}, pin::FirstRun::on_trigger);
}

void PinTrace::on_valid() {
    std::string e = sc_core::sc_time_stamp().to_string() + (valid.read() ? " 34 rises" : " 34 falls");
    if (valid.read())
        e += " " + std::to_string(x.read()) + " " + std::to_string(y.read()) + " " + std::to_string(z.read());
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
    : bench(pin_bench(pin_config, jobs)),
      rtl("rtl_device", rtl_config),
      rtl_pins("rtl_"),
      pin_trace("pin_trace"),
      rtl_trace("rtl_trace") {
    // The Verilated device reads the testbench's nets and drives its own outputs.
    const pin::PinBundle& p = bench->pins();
#define NORMGEN_BIND_RTL(name, carries, driven_by, idle) \
    NORMGEN_IF_INPUT(driven_by, rtl.name(p.name);) NORMGEN_IF_OUTPUT(driven_by, rtl.name(rtl_pins.name);)
    NORMGEN_PINS(NORMGEN_BIND_RTL)
#undef NORMGEN_BIND_RTL
    for (auto [trace, pins] :
         {std::pair{&pin_trace, &p}, std::pair{&rtl_trace, static_cast<const pin::PinBundle*>(&rtl_pins)}}) {
        trace->valid(pins->pin_34_valid);
        trace->busy(pins->pin_35_busy);
        trace->x(pins->pin_24_x);
        trace->y(pins->pin_25_y);
        trace->z(pins->pin_26_z);
    }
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
