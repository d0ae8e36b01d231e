#include "sim/testbench.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include <normgen/pin/device_trace.hpp>
#include <normgen/ref/input_error.hpp>
#include "coverage/configuration.hpp"
#include "coverage/model.hpp"
#include "coverage/timing.hpp"
#include "trace/bus_format.hpp"
#include "sim/main_stack_bounds.hpp"

namespace normgen::tb {

namespace {
const TestbenchOptions& checked(const TestbenchOptions& o) {
    if (o.model == Model::tlm) throw std::invalid_argument("the testbench's device slot holds the pin or rtl model");
    if (o.model == Model::rtl && !o.delays.is_zero())
        throw std::invalid_argument("the rtl device has zero delays only (delays apply to the pin-level model)");
    if (!o.vcd_path.empty() && o.vcd_stream) throw std::invalid_argument("a VCD file or a VCD stream, not both");
    return o;
}
}  // namespace

Testbench::Testbench(sc_core::sc_module_name name, const TestbenchOptions& o)
    : sc_module(name),
      options_(checked(o)),
      pin_device_(o.model == Model::pin ? std::make_unique<pin::NormalsDevice>("device", o.config, o.delays) : nullptr),
      rtl_device_(o.model == Model::rtl
                      ? std::make_unique<rtl::VerilatedDevice>("device", o.config, coverage::verilator_coverage_file())
                      : nullptr),
      clock_("clock_32", o.clock_period),
      driver_("driver", o.clock_period, o.timing),
      monitor_("monitor"),
      checker_("handshake_checker"),
      protocol_checker_("protocol_checker", o.clock_period),
      scoreboard_(o.config, o.keep_records, o.keep_rows, o.model == Model::rtl ? "rtl" : "pin") {
    pins_.bind(pin_device_ ? static_cast<sc_core::sc_module&>(*pin_device_) : *rtl_device_);
    for (sc_core::sc_module* user :
         std::initializer_list<sc_core::sc_module*>{&driver_, &monitor_, &checker_, &protocol_checker_})
        pins_.bind(*user);
    clock_.clock(pins_.pin_32_clock);
    coverage::sample_configuration(o.config,
                                   o.model == Model::rtl ? coverage::DeviceSlot::rtl : coverage::DeviceSlot::pin);
    coverage::sample_delay_profile(o.delays, o.config.arith.width);

    driver_.set_clock(clock_);
    driver_.add_listener(scoreboard_);
    driver_.add_listener(checker_);
    monitor_.add_listener(scoreboard_);

    if (o.timing_checks)
        timing_checker_ = std::make_unique<TimingChecker>("timing_checker", pin_device_.get(), pins_, *o.timing_checks,
                                                          o.delays, o.clock_period, checker_);
    if (!o.vcd_path.empty()) {
        vcd_file_ = std::make_unique<std::ofstream>(vcd_file_path());
        if (!*vcd_file_)
            throw FieldError({"vcd"}, "vcd: cannot write '" + vcd_file_path() + "': " + std::strerror(errno));
    }
    if (std::ostream* vcd = vcd_file_ ? vcd_file_.get() : o.vcd_stream) {
        vcd_ = std::make_unique<trace::VcdWriter>(*vcd);
        vcd_->set_time_unit(1, sc_core::SC_PS);
        if (pin_device_) pin::trace_device(vcd_.get(), *pin_device_, pins_);
        else pin::trace_pins(vcd_.get(), o.config, pins_);
        if (o.vcd_decimal_copies)
            vcd_->add_decimal_copies(
                [&o](const std::string& name) { return trace::bus_format(name, o.config).fraction; },
                trace::decimal_copy_suffix);
    }
}

const pin::NormalsDevice& Testbench::device() const {
    if (!pin_device_) throw std::logic_error("the testbench runs the rtl device: it has no pin-level device");
    return *pin_device_;
}

Testbench::~Testbench() = default;

std::string Testbench::vcd_file_path() const {
    const std::string& p = options_.vcd_path;
    return p.size() > 4 && p.compare(p.size() - 4, 4, ".vcd") == 0 ? p : p + ".vcd";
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
    const sc_core::sc_time budget = static_cast<double>(budget_cycles_) * options_.clock_period +
                                    static_cast<double>(budget_cycles_) * per_line_loads / 16.0;
    sc_core::sc_start(budget);
    restore_main_stack_bounds();
    if (vcd_) vcd_->close();  // its last time stamp is where the run ended
    if (vcd_file_ && !vcd_file_->flush()) throw FieldError({"vcd"}, "vcd: writing '" + vcd_file_path() + "' failed");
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
    if (r.errors) coverage::mark_failed();
    return r;
}

}  // namespace normgen::tb
