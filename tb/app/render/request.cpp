#include "app/render/request.hpp"

#include <normgen/explore/form_registry.hpp>
#include <normgen/ref/input_error.hpp>
#include "app/render/session.hpp"
#include <normgen/tlm/supported_config.hpp>

namespace normgen::tb {

namespace {
// The device the SystemC models stand for: the corrected preset at the requested arithmetic.
DeviceConfig simulated_config(const RenderOptions& r, const ref::ArithConfig& arith, const render::SpanDevice& device) {
    DeviceConfig config = DeviceConfig::preset("corrected");
    config.arith = arith;
    if (r.model == "ref") return config;
    if (r.model != "pin" && r.model != "tlm")
        throw InputError("--model must be ref, pin or tlm, got '" + r.model + "'");
    if (device.form().name() != "patent")
        throw InputError("--model " + r.model + " simulates the patent's device: it needs --form patent, got '" +
                         device.form().name() + "'");
    if (r.size > max_simulated_size)
        throw InputError("--size must be at most " + std::to_string(max_simulated_size) + " with --model " + r.model +
                         " (one simulated line per span), got " + std::to_string(r.size));
    if (const std::string why = tlm_model::unsupported_reason(config); !why.empty())
        throw InputError("--model " + r.model + ": the SystemC models do not run this configuration (" + why + ")");
    return config;
}
}  // namespace

void render_session(const RenderOptions& r, const std::string& command_line, std::ostream& out) {
    ref::ArithConfig arith = r.arith;
    arith.rounding = ref::parse_rounding(r.rounding);
    const render::SpanDevice device(explore::make_form(r.form, "--form"), arith);
    RenderRequest request{command_line, r.surface,      r.size, std::nullopt, simulated_config(r, arith, device),
                          r.rounding,   r.specular_exp, r.csv,  "--csv"};
    if (r.model != "ref") request.model = model_named(r.model);  // pin or tlm, checked by simulated_config
    render_session(request, device, out);
}

}  // namespace normgen::tb
