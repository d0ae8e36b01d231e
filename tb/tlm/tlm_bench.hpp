#pragma once
// One elaboration with one LineInitiator per target: the TLM model, the pin transactor, or both
// side by side running the same lines at the same times (equivalence runs, `normgen compare`),
// each initiator on the word or the block read path; each target with its coverage monitor.
#include <memory>
#include <vector>

#include "coverage/tlm_monitor.hpp"
#include "tlm/line_initiator.hpp"
#include <normgen/tlm/line_timing.hpp>
#include <normgen/tlm/register_target.hpp>

namespace normgen::tb {

enum class TlmTarget { tlm_model, pin_transactor };

// One target and how its initiator reads the normals.
struct TlmRun {
    TlmRun(TlmTarget t, ReadPath path = ReadPath::word) : target(t), read_path(path) {}
    TlmTarget target;
    ReadPath read_path;
};

struct TlmBenchOptions {
    DeviceConfig config;
    sc_core::sc_time clock_period = sc_core::sc_time(100, sc_core::SC_NS);
    tlm_model::SequenceTiming timing;
    std::uint64_t fifo_depth = 0;                  // 0: a whole line
    std::optional<sc_core::sc_time> quantum;       // decouple the TLM model's initiator
};

class TlmBench : public sc_core::sc_module {
public:
    TlmBench(sc_core::sc_module_name name, const TlmBenchOptions& options, const std::vector<TlmRun>& runs);

    void add_line(const TlmLine& line);  // to every initiator
    // Simulates until every initiator is through its lines; false if the time budget ran out first.
    bool run();

    std::size_t targets() const { return initiators_.size(); }
    const LineInitiator& initiator(std::size_t i) const { return *initiators_[i]; }
    LineInitiator& initiator(std::size_t i) { return *initiators_[i]; }
    const tlm_model::RegisterTarget& target(std::size_t i) const { return *targets_[i]; }

private:
    void start_of_simulation() override;

    TlmBenchOptions options_;
    std::vector<std::unique_ptr<tlm_model::RegisterTarget>> targets_;
    std::vector<std::unique_ptr<LineInitiator>> initiators_;
    std::vector<std::unique_ptr<coverage::TlmMonitor>> monitors_;  // of the TLM models (a transactor has its own)
    std::size_t running_ = 0;
    sc_core::sc_time budget_;
};

}  // namespace normgen::tb
