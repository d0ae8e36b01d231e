#include "app/common/model.hpp"

namespace normgen::tb {

std::optional<Model> model_named(const std::string& name) {
    for (const Model m : {Model::pin, Model::tlm, Model::rtl})
        if (name == to_string(m)) return m;
    return std::nullopt;
}

const char* to_string(Model model) {
    switch (model) {
        case Model::tlm: return "tlm";
        case Model::rtl: return "rtl";
        case Model::pin: break;
    }
    return "pin";
}

bool has_pins(Model model) { return model != Model::tlm; }

bool takes_delays(Model model) { return model == Model::pin; }

const char* why_no_delays(Model model) {
    return model == Model::tlm ? "the TLM model has no pins or delays" : "the rtl device has zero delays";
}

}  // namespace normgen::tb
