#pragma once
// The platform's CPU: the user's own initiator. For each line it writes the set-up into
// normgen's registers, starts it, waits for DONE, fetches the normals in one RESULT_BLOCK burst,
// copies them to RAM and checks them, code for code, against normgen's reference arithmetic.
#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>

#include <array>
#include <cstdint>
#include <vector>

#include <normgen/ref/device_config.hpp>
#include <normgen/ref/vec3.hpp>

struct LineRequest {
    normgen::ref::Vec3 na, nb;
    long long pixels;
};

struct Cpu : sc_core::sc_module {
    tlm_utils::simple_initiator_socket<Cpu> socket{"socket"};

    // print_csv: also print the first line's normals as CSV rows t,x_code,y_code,z_code (as `normgen ref --csv`).
    Cpu(sc_core::sc_module_name name, const normgen::DeviceConfig& config, std::vector<LineRequest> lines,
        bool print_csv);
    bool passed() const { return passed_; }

private:
    void run();
    void transport(tlm::tlm_command command, std::uint64_t address, unsigned char* data, unsigned length);
    void write_word(std::uint64_t address, std::uint32_t value);
    std::uint32_t read_word(std::uint64_t address);
    bool draw(const LineRequest& request, std::uint64_t ram_address);

    normgen::DeviceConfig config_;
    std::vector<LineRequest> lines_;
    bool print_csv_;
    bool passed_ = false;
};
