#include "coverage/tlm.hpp"

#include <normgen/tlm/register_map.hpp>
#include "coverage/model.hpp"

namespace normgen::coverage {

namespace reg = tlm_model::reg;

namespace {
// The register an address falls in, as its index in `register_names`.
const std::vector<std::string> register_names{"id",
                                              "config_widths",
                                              "config_variant",
                                              "fifo_depth",
                                              "control_start",
                                              "control_reset",
                                              "control_pop",
                                              "status",
                                              "strobes",
                                              "done",
                                              "n0",
                                              "n1",
                                              "cos",
                                              "count",
                                              "wait_result",
                                              "result",
                                              "result_index",
                                              "result_block"};

double register_index(std::uint32_t a, std::uint32_t value) {
    if (a >= reg::result_block) return 17;
    if (a == reg::control)
        return value & tlm_model::control_bits::start ? 4 : value & tlm_model::control_bits::reset ? 5 : 6;
    if (a < reg::control) return a / 4;  // id, config_widths, config_variant, fifo_depth
    if (a < reg::n0_base) return 7 + (a - reg::status) / 4;
    if (a < reg::n1_base) return 10;
    if (a < reg::cos_lo) return 11;
    if (a < reg::count) return 12;
    if (a == reg::count) return 13;
    if (a == reg::wait_result) return 14;
    return a < reg::result_index ? 15 : 16;
}

void register_bins(Coverpoint& cp, const std::vector<std::string>& which) {
    for (std::size_t i = 0; i < register_names.size(); ++i)
        for (const std::string& w : which)
            if (w == register_names[i]) cp.value(w, static_cast<double>(i));
}
}  // namespace

Covergroup make_tlm() {
    Covergroup g("tlm");
    register_bins(g.coverpoint("read"),
                  {"id", "config_widths", "config_variant", "fifo_depth", "status", "strobes", "done", "n0", "n1",
                   "cos", "count", "wait_result", "result", "result_index", "result_block"});
    register_bins(g.coverpoint("written"),
                  {"control_start", "control_reset", "control_pop", "n0", "n1", "cos", "count"});
    g.coverpoint("fifo").enumerated({"empty", "partial", "full", "overflowed"});
    const double burst = reg::block_size / reg::block_record;
    g.coverpoint("result_block_records").value("1", 1).range("2_to_127", 2, burst - 1).value("128", burst);
    g.coverpoint("start").enumerated({"accepted", "refused"});
    g.coverpoint("decoupling").enumerated({"quantum_off", "quantum_on"});
    return g;
}

void sample_tlm_access(bool write, std::uint32_t address, std::uint32_t value) {
    if (active()) model().tlm.sample({{write ? "written" : "read", register_index(address, value)}});
}

void sample_tlm_fifo(std::uint64_t level, std::uint64_t fifo_depth, bool overflowed) {
    if (!active()) return;
    Covergroup& g = model().tlm;
    if (overflowed) g.sample({{"fifo", 3}});
    g.sample({{"fifo", level == 0 ? 0.0 : level >= fifo_depth ? 2.0 : 1.0}});
}

void sample_tlm_block(std::uint32_t records) {
    if (active()) model().tlm.sample({{"result_block_records", static_cast<double>(records)}});
}

void sample_tlm_start(bool refused) {
    if (active()) model().tlm.sample({{"start", refused ? 1.0 : 0.0}});
}

void sample_tlm_decoupling(bool quantum) {
    if (active()) model().tlm.sample({{"decoupling", quantum ? 1.0 : 0.0}});
}

}  // namespace normgen::coverage
