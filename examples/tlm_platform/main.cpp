// A virtual platform with normgen in it: CPU -> bus -> { RAM at 0x0, normgen at 0x4000'0000 }.
// With --csv it also prints the first line's normals as CSV. Exit 0 when every line's normals equal normgen's reference arithmetic code for code.
#include <systemc>

#include <cstdlib>
#include <cstring>

#include <normgen/tlm/normals_tlm_model.hpp>

#include "bus.hpp"
#include "cpu.hpp"
#include "memory.hpp"

int sc_main(int argc, char* argv[]) {
    const bool print_csv = argc > 1 && std::strcmp(argv[1], "--csv") == 0;
    const normgen::DeviceConfig config = normgen::DeviceConfig::preset("corrected");
    normgen::tlm_model::NormalsTlmModel normals("normals", config, sc_core::sc_time(10, sc_core::SC_NS));
    Memory ram("ram", Bus::ram_size);
    Bus bus("bus");
    Cpu cpu("cpu", config,
            {{{0, 0, 1}, {1, 0, 0}, 8}, {{0.2, 0.3, 0.9}, {-0.5, 0.1, 0.8}, 64}, {{1, 1, 0}, {0, 1, 1}, 120}},
            print_csv);
    cpu.socket.bind(bus.cpu_side);
    bus.to_ram.bind(ram.socket);
    bus.to_normgen.bind(normals.socket);
    sc_core::sc_start();
    return cpu.passed() ? EXIT_SUCCESS : EXIT_FAILURE;
}
