#pragma once
// The render `normgen render`'s options ask for (app/render/options): the image's device, and with
// --model pin|tlm the limits of the simulated device.
#include <ostream>
#include <string>

#include "app/render/options.hpp"

namespace normgen::tb {

// The surface rendered through the requested device (tb::render_session); `command_line` heads the CSV.
void render_session(const RenderOptions& options, const std::string& command_line, std::ostream& out);

}  // namespace normgen::tb
