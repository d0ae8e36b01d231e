#include <normgen/rtl/verilated_device.hpp>

#include <normgen/pin/process.hpp>

namespace normgen::rtl {

VerilatedDevice::VerilatedDevice(sc_core::sc_module_name name, const DeviceConfig& config, std::string coverage_file)
    : sc_module(name), config_(config), twin_("twin", config), coverage_file_(std::move(coverage_file)) {
#define NORMGEN_INPUT_PORT(name, carries, driven_by, idle) NORMGEN_IF_INPUT(driven_by, name, )
    pin::spawn_method(*this, &VerilatedDevice::evaluate, "evaluate", {NORMGEN_PINS(NORMGEN_INPUT_PORT)});
#undef NORMGEN_INPUT_PORT
}

void VerilatedDevice::end_of_elaboration() {
    library_ =
        verilated_library(device_verilog(twin_.device(), verilog_header(config_)), config_, !coverage_file_.empty());
    model_ = std::make_unique<VerilatedModel>(library_);
}

VerilatedDevice::~VerilatedDevice() {
    if (model_ && !coverage_file_.empty()) model_->write_coverage(coverage_file_);
}

void VerilatedDevice::evaluate() {
    // The glue's order (verilated_library.cpp): the pins in pin_list.hpp's order, inputs then outputs.
#define NORMGEN_READ(name, carries, driven_by, idle) \
    NORMGEN_IF_INPUT(driven_by, static_cast<std::uint64_t>((name).read()), )
    const std::uint64_t in[glue_inputs] = {NORMGEN_PINS(NORMGEN_READ)};
#undef NORMGEN_READ
    std::int64_t out[glue_outputs];
    model_->eval(in, out);
    const std::int64_t* next = out;
#define NORMGEN_WRITE(name, carries, driven_by, idle) \
    NORMGEN_IF_OUTPUT(driven_by, (name).write(static_cast<pin::PinValue<pin::Carries::carries>>(*next++));)
    NORMGEN_PINS(NORMGEN_WRITE)
#undef NORMGEN_WRITE
}

}  // namespace normgen::rtl
