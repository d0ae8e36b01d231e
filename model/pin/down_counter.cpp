#include <normgen/pin/down_counter.hpp>

#include <normgen/ref/fixed_point.hpp>
#include <normgen/pin/process.hpp>

namespace normgen::pin {

DownCounter::DownCounter(sc_core::sc_module_name name, int width, sc_core::sc_time delay)
    : sc_module(name),
      data("data"),
      load_n("load_n"),
      count_down("count_down"),
      borrow_n("borrow_n"),
      width_(width),
      borrow_driver_(borrow_n, delay) {
    spawn_method(*this, &DownCounter::evaluate, "evaluate", {data, load_n, count_down});
}

void DownCounter::evaluate() {
    const std::uint64_t mask = ref::low_mask(width_);
    if (!load_n.read()) count_ = static_cast<std::uint64_t>(data.read()) & mask;
    else if (count_down.posedge()) count_ = (count_ - 1) & mask;
    borrow_driver_.write(!(count_ == 0 && !count_down.read()));
}

}  // namespace normgen::pin
