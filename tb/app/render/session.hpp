#pragma once
// `normgen render` end to end: the scene rasterised with every span through `device` (or, for
// the SystemC models, through the simulated spans), the per-pixel CSV with its header, and the
// summary on `out`.
#include <ostream>
#include <string>

#include <normgen/ref/device_config.hpp>
#include <normgen/render/span_device.hpp>

namespace normgen::tb {

enum class RenderModel { ref, tlm, pin };

struct RenderJob {
    std::string command_line;  // for the CSV header
    std::string surface;
    int size = 0;
    RenderModel model = RenderModel::ref;
    DeviceConfig config;  // the device the SystemC models stand for; its arith is the device's
    std::string rounding;
    double specular_exp = 20;
    std::string csv_path, csv_name;  // the file, and the name its errors give it
};

const char* to_string(RenderModel model);

void render_session(const RenderJob& job, const render::SpanDevice& device, std::ostream& out);

}  // namespace normgen::tb
