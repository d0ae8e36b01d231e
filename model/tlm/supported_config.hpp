#pragma once
// Which configurations the TLM model can stand for. The literal switches that leave the control
// unit or the loads broken (OP3 S grounded, OP4 D of 41 from /Q, OP5 text multiplexer select,
// OP8 claim wiring of pin 27) have no transaction-level meaning: the TLM model does not imitate
// the failure, it says so (STATUS.CONFIG_ERROR, an SC_REPORT_ERROR, START answered with
// TLM_GENERIC_ERROR_RESPONSE). The literal arithmetic (OP1 carry-in 0, OP9 counter load n-2)
// and the falling Start edge (OP6) work and are modelled.
#include <string>
#include <vector>

#include <normgen/ref/device_config.hpp>

namespace normgen::tlm_model {

// Empty when the TLM model covers `config`; else one sentence per broken open point, naming its
// Variant field (flip_flop_set, ff41_data, mux_select, pin27_wiring) as unsupported_fields lists them.
std::string unsupported_reason(const DeviceConfig& config);
std::vector<std::string> unsupported_fields(const DeviceConfig& config);

// The CONFIG_VARIANT register.
std::uint32_t variant_register(const DeviceConfig& config);

}  // namespace normgen::tlm_model
