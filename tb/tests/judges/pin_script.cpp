#include "tests/judges/pin_script.hpp"

#include <normgen/pin/process.hpp>

namespace normgen::test {

using sc_core::SC_NS;
using sc_core::sc_time;

namespace {
std::vector<Finding> recorded;

void record(const sc_core::sc_report& report, const sc_core::sc_actions&) {
    const std::string type = report.get_msg_type();
    if (type.rfind("normgen/", 0) == 0) recorded.push_back({report.get_severity(), type, report.get_msg()});
    if (report.get_severity() == sc_core::SC_FATAL) throw report;
}
}  // namespace

std::vector<Finding>& capture_findings() {
    sc_core::sc_report_handler::set_handler(record);
    return recorded;
}

std::vector<Finding> findings_of(const std::string& type, const std::string& kind) {
    std::vector<Finding> found;
    for (const Finding& f : recorded)
        if (f.type == type && f.message.rfind(kind + ":", 0) == 0) found.push_back(f);
    return found;
}

PinScript::PinScript(sc_core::sc_module_name name, const ScriptOptions& o, Script script)
    : sc_module(name),
      options(o),
      clock("clock_32", o.period),
      monitor("monitor"),
      handshake("handshake_checker"),
      protocol("protocol_checker", o.period),
      scoreboard(o.config, false),
      script_(std::move(script)) {
    for (sc_core::sc_module* user : std::initializer_list<sc_core::sc_module*>{&monitor, &handshake, &protocol})
        pins.bind(*user);
    clock.clock(pins.pin_32_clock);
    monitor.add_listener(scoreboard);
    if (o.timing)
        timing = std::make_unique<tb::TimingChecker>("timing_checker", nullptr, pins, *o.timing, o.delays, o.period,
                                                     handshake);
    pin::spawn_thread(*this, &PinScript::run, "run");
}

void PinScript::run() {
    wait(sc_time(1, sc_core::SC_US));  // past power-up
    script_(*this);
}

void PinScript::low_pulse(pin::Wire& wire, sc_time width) {
    wire.write(false);
    wait(width);
    wire.write(true);
}

void PinScript::load(const ref::LineSetup& s) {
    pin::Bus* n0[3] = {&pins.pin_16_x_n0, &pins.pin_18_y_n0, &pins.pin_20_z_n0};
    pin::Bus* n1[3] = {&pins.pin_17_x_n1, &pins.pin_19_y_n1, &pins.pin_21_z_n1};
    for (int i = 0; i < 3; ++i) {
        n0[i]->write(s.n0[i]);
        n1[i]->write(s.n1[i]);
    }
    pins.pin_22_cos.write(s.cos_code);
    pins.pin_23_count.write(s.counter);
    wait(sc_time(50, SC_NS));
    for (pin::Wire* w : {&pins.pin_27_write_n0, &pins.pin_28_write_n1, &pins.pin_29_write_cos, &pins.pin_30_load_n}) {
        low_pulse(*w, sc_time(30, SC_NS));
        wait(sc_time(50, SC_NS));
    }
}

void PinScript::start() { low_pulse(pins.pin_31_start_n, sc_time(30, SC_NS)); }

void PinScript::reset_pulse() { low_pulse(pins.pin_33_reset_n, sc_time(30, SC_NS)); }

void PinScript::begin(const tb::LineJob& job) {
    scoreboard.begin_line(job);
    handshake.begin_line(job);
}

void PinScript::end(tb::LineEnd how) {
    scoreboard.end_line(how);
    handshake.end_line(how);
}

void PinScript::busy(bool level) { pins.pin_35_busy.write(level); }

void PinScript::wait_fall() { wait(pins.pin_32_clock.negedge_event()); }
void PinScript::wait_rise() { wait(pins.pin_32_clock.posedge_event()); }

void PinScript::strobe(const std::array<ref::code_t, 3>& codes) {
    pins.pin_24_x.write(codes[0]);
    pins.pin_25_y.write(codes[1]);
    pins.pin_26_z.write(codes[2]);
    wait_rise();
    pins.pin_34_valid.write(true);
    wait_fall();
    pins.pin_34_valid.write(false);
}

void PinScript::play_line(const tb::LineJob& job, const std::vector<std::array<ref::code_t, 3>>& codes) {
    load(job.setup);
    begin(job);
    start();
    wait_fall();
    busy(true);
    for (const auto& c : codes) strobe(c);
    busy(false);
    wait(sc_time(10, SC_NS));
    end();
    wait(3 * options.period);
}

std::vector<std::array<ref::code_t, 3>> PinScript::reference_codes(const tb::LineJob& job) const {
    std::vector<std::array<ref::code_t, 3>> codes;
    for (const ref::ReferenceNormal& n : ref::reference_line(job.setup, options.config.arith, job.expected_strobes))
        codes.push_back(n.code);
    return codes;
}

tb::LineJob PinScript::job(ref::Vec3 na, ref::Vec3 nb, long long pixels) const {
    return {ref::setup_line(na, nb, pixels, options.config), options.config.variant.strobes_per_line(pixels)};
}

std::unique_ptr<PinScript> run_script(const ScriptOptions& options, PinScript::Script script, sc_time duration) {
    capture_findings();
    sc_core::sc_report_handler::set_actions("/OSCI/SystemC", sc_core::SC_INFO, sc_core::SC_DO_NOTHING);
    auto bench = std::make_unique<PinScript>("script", options, std::move(script));
    sc_core::sc_start(duration);
    if (bench->timing) bench->timing->finish();
    return bench;
}

}  // namespace normgen::test
