#pragma once
// Counter 14, read as cascaded 74193s used for counting down: an active-low parallel load
// (pin 30) that is level-sensitive and asynchronous, a decrement on each rising edge of the
// count-down input (net 36), and a borrow output (net 37) that is low while the count is zero
// and the count-down input is low. The count-up input of the 74193 is unused (tied high).
#include <cstdint>

#include <normgen/pin/delay_profile.hpp>
#include <normgen/pin/output_driver.hpp>
#include <normgen/pin/types.hpp>

namespace normgen::pin {

class DownCounter : public sc_core::sc_module {
public:
    BusIn data;
    WireIn load_n;
    WireIn count_down;
    WireOut borrow_n;

    DownCounter(sc_core::sc_module_name name, int width, sc_core::sc_time delay);
    int width() const { return width_; }
    const std::uint64_t& count() const { return count_; }  // traced in the VCD

private:
    void evaluate();
    int width_;
    std::uint64_t count_ = 0;
    OutputDriver<bool> borrow_driver_;
};

}  // namespace normgen::pin
