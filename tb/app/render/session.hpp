#pragma once
// `normgen render` end to end: the scene rasterised with every span through `device` (or, for
// the SystemC models, through the simulated spans), the per-pixel CSV with its header, and the
// summary on `out`.
#include <optional>
#include <ostream>
#include <string>

#include <normgen/ref/device_config.hpp>
#include <normgen/render/span_device.hpp>
#include "app/common/model.hpp"

namespace normgen::tb {

struct RenderRequest {
    std::string command_line;  // for the CSV header
    std::string surface;
    int size = 0;
    std::optional<Model> model;  // pin or tlm; none: the reference arithmetic alone
    DeviceConfig config;  // the device the SystemC models stand for; its arith is the device's
    std::string rounding;
    double specular_exp = 20;
    std::string csv_path, csv_name;  // the file, and the name its errors give it
};

void render_session(const RenderRequest& request, const render::SpanDevice& device, std::ostream& out);

}  // namespace normgen::tb
