#include "app/render/request.hpp"

#include <normgen/explore/form_registry.hpp>
#include <normgen/ref/input_error.hpp>
#include "app/render/session.hpp"
#include <normgen/tlm/supported_config.hpp>

namespace normgen::tb {

namespace {
// The device the SystemC models stand for: the corrected preset at the requested arithmetic.
DeviceConfig simulated_config(const std::string& model, const RenderImageRequest& image) {
    DeviceConfig config = DeviceConfig::preset("corrected");
    config.arith = image.arith;
    if (model == "ref") return config;
    if (model != "pin" && model != "tlm") throw InputError("--model must be ref, pin or tlm, got '" + model + "'");
    if (image.device->form().name() != "patent")
        throw InputError("--model " + model + " simulates the patent's device: it needs --form patent, got '" +
                         image.device->form().name() + "'");
    if (image.size > max_simulated_size)
        throw InputError("--size must be at most " + std::to_string(max_simulated_size) + " with --model " + model +
                         " (one simulated line per span), got " + std::to_string(image.size));
    if (const std::string why = tlm_model::unsupported_reason(config); !why.empty())
        throw InputError("--model " + model + ": the SystemC models do not run this configuration (" + why + ")");
    return config;
}
}  // namespace

void render_session(const RenderOptions& r, const std::string& command_line, std::ostream& out) {
    const RenderImageRequest image = render_image_request(r);
    const std::string model = render_model(r);
    RenderRequest request{command_line,
                          image.surface,
                          image.size,
                          std::nullopt,
                          simulated_config(model, image),
                          ref::to_string(image.arith.rounding),
                          image.phong.exponent,
                          *r.csv,
                          "--csv"};
    if (model != "ref") request.model = model_named(model);  // pin or tlm, checked by simulated_config
    render_session(request, *image.device, out);
}

}  // namespace normgen::tb
