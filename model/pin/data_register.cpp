#include <normgen/pin/data_register.hpp>

#include <normgen/ref/datapath.hpp>
#include <normgen/pin/process.hpp>

namespace normgen::pin {

DataRegister::DataRegister(sc_core::sc_module_name name, int width, Coding coding, RegisterOutput output,
                           sc_core::sc_time delay)
    : sc_module(name),
      data("data"),
      write("write"),
      out(output == RegisterOutput::inverted ? "out_n" : "out"),
      width_(width),
      coding_(coding),
      output_(output),
      out_driver_(out, delay) {
    // Initialised too: the output shows the power-up contents (0).
    spawn_method(*this, &DataRegister::store, "store", {write.pos()});
}

void DataRegister::store() {
    if (write.posedge()) {
        const std::uint64_t raw = static_cast<std::uint64_t>(data.read()) & ref::low_mask(width_);
        stored_ = coding_ == Coding::twos_complement ? ref::from_raw(raw, width_) : static_cast<bus_t>(raw);
    }
    out_driver_.write(output_ == RegisterOutput::inverted ? ref::inverted_output(stored_, width_) : stored_);
}

}  // namespace normgen::pin
