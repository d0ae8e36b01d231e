#include "tlm/tlm_bench.hpp"

#include "sim/main_stack_bounds.hpp"
#include <normgen/tlm/normals_tlm_model.hpp>
#include "tlm/pin_transactor.hpp"
#include "coverage/configuration.hpp"

namespace normgen::tb {

using sc_core::sc_time;

TlmBench::TlmBench(sc_core::sc_module_name name, const TlmBenchOptions& o, const std::vector<TlmRun>& runs)
    : sc_module(name), options_(o) {
    coverage::sample_configuration(o.config, coverage::DeviceSlot::tlm);
    for (const TlmRun& r : runs) {
        const bool model = r.target == TlmTarget::tlm_model;
        const std::string suffix = std::to_string(targets_.size());
        if (model) {
            targets_.push_back(std::make_unique<tlm_model::NormalsTlmModel>(("tlm_model_" + suffix).c_str(), o.config,
                                                                            o.clock_period, o.timing, o.fifo_depth));
            monitors_.push_back(std::make_unique<coverage::TlmMonitor>(*targets_.back()));
        } else {
            targets_.push_back(std::make_unique<PinTransactor>(("pin_transactor_" + suffix).c_str(), o.config,
                                                               o.clock_period, o.timing, o.fifo_depth));
        }
        initiators_.push_back(std::make_unique<LineInitiator>(("initiator_" + suffix).c_str(),
                                                              model ? o.quantum : std::nullopt, r.read_path));
        initiators_.back()->socket.bind(targets_.back()->socket);
        initiators_.back()->on_finished([this] {
            if (--running_ == 0) sc_core::sc_stop();
        });
    }
    running_ = initiators_.size();
}

void TlmBench::add_line(const TlmLine& line) {
    for (auto& i : initiators_) i->add_line(line);
    const tlm_model::ClockTimeline clock(options_.clock_period);
    const long long cycles =
        tlm_model::strobes_for_count(static_cast<std::uint64_t>(line.setup.counter), options_.config.counter_width) +
        16;
    budget_ += line.gap + line.reset_after.value_or(sc_core::SC_ZERO_TIME) +
               tlm_model::start_command_duration(options_.timing) + tlm_model::reset_command_duration(options_.timing) +
               static_cast<double>(cycles) * clock.cycle();
}

void TlmBench::start_of_simulation() {
    // Findings are SC_REPORT_ERRORs that the caller counts; they must not abort the run.
    sc_core::sc_report_handler::set_actions(sc_core::SC_ERROR, sc_core::SC_DISPLAY | sc_core::SC_LOG);
    sc_core::sc_report_handler::set_actions("/OSCI/SystemC", sc_core::SC_INFO, sc_core::SC_DO_NOTHING);
}

bool TlmBench::run() {
    sc_core::sc_start(budget_ + budget_);
    tb::restore_main_stack_bounds();
    for (const auto& i : initiators_)
        if (!i->finished()) return false;
    return true;
}

}  // namespace normgen::tb
