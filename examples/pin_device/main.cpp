// normgen's pin-level device (Fig. 1) in the user's own sc_main: a clock on pin 32, the user's
// Fig. 5 driver on the rest, every pin traced to pin_device.vcd. Exit 0 when each line's normals
// equal normgen's reference arithmetic code for code.
#include <systemc>

#include <cstdlib>
#include <iostream>

#include <normgen/pin/device.hpp>
#include <normgen/pin/pin_bundle.hpp>
#include <normgen/ref/reference_line.hpp>

#include "clock.hpp"
#include "fig5_driver.hpp"

int sc_main(int argc, char* argv[]) {
    const char* vcd = argc > 1 ? argv[1] : "pin_device";  // file name without .vcd
    const normgen::DeviceConfig config = normgen::DeviceConfig::preset("corrected");
    const std::vector<normgen::ref::LineSetup> lines = {
        normgen::ref::setup_line({0, 0, 1}, {1, 0, 0}, 6, config),
        normgen::ref::setup_line({0.3, -0.2, 0.9}, {-0.4, 0.5, 0.7}, 40, config)};

    normgen::pin::PinBundle pins;
    normgen::pin::NormalsDevice device("device", config);
    Clock clock("clock", sc_core::sc_time(100, sc_core::SC_NS));
    Fig5Driver driver("driver", lines);
    pins.bind(device);
    pins.bind(clock);
    pins.bind(driver);

    sc_core::sc_trace_file* trace = sc_core::sc_create_vcd_trace_file(vcd);
#define TRACE_PIN(name, carries, driven_by, idle) sc_core::sc_trace(trace, pins.name, #name);
    NORMGEN_PINS(TRACE_PIN)
#undef TRACE_PIN
    sc_core::sc_start();
    sc_core::sc_close_vcd_trace_file(trace);

    bool passed = driver.received().size() == lines.size();
    for (std::size_t k = 0; k < lines.size() && passed; ++k) {
        const long long count = config.variant.strobes_per_line(lines[k].pixels);
        const auto expected = normgen::ref::reference_line(lines[k], config.arith, count);
        const auto& got = driver.received()[k];
        long long equal = 0;
        for (std::size_t i = 0; i < got.size() && i < expected.size(); ++i)
            equal += got[i][0] == expected[i].code[0] && got[i][1] == expected[i].code[1] &&
                     got[i][2] == expected[i].code[2];
        const bool line_ok = got.size() == expected.size() && equal == static_cast<long long>(got.size());
        std::cout << "line of " << lines[k].pixels << " pixels: " << got.size() << " normals on 24-26, " << equal
                  << " equal to normgen::ref" << (line_ok ? "" : "  <-- MISMATCH") << '\n';
        passed = line_ok;
    }
    std::cout << "traced every pin to " << vcd << ".vcd\n";
    return passed ? EXIT_SUCCESS : EXIT_FAILURE;
}
