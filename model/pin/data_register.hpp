#pragma once
// Edge-triggered parallel register (46, 49, 13): the rising edge of `write` stores `data`.
// Register 46 drives its inverted output (Fig. 3); 49 and 13 their direct output.
#include <normgen/pin/delay_profile.hpp>
#include <normgen/pin/output_driver.hpp>
#include <normgen/pin/types.hpp>

namespace normgen::pin {

enum class RegisterOutput { direct, inverted };
enum class Coding { twos_complement, unsigned_binary };  // registers 46/49 / register 13

class DataRegister : public sc_core::sc_module {
public:
    BusIn data;
    WireIn write;
    BusOut out;

    DataRegister(sc_core::sc_module_name name, int width, Coding coding, RegisterOutput output, sc_core::sc_time delay);
    int width() const { return width_; }
    RegisterOutput output() const { return output_; }
    const bus_t& stored() const { return stored_; }   // register contents (traced by reference in the VCD)

private:
    void store();
    int width_;
    Coding coding_;
    RegisterOutput output_;
    bus_t stored_ = 0;
    OutputDriver<bus_t> out_driver_;
};

}  // namespace normgen::pin
