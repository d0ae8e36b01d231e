// A minimal virtual-platform initiator for the TLM model of UA 18419 U (docs/tlm.md): it sets
// up one line, starts it, reads every normal as 34 strobes it, and waits for 35 to fall; then
// runs the line again the fast way: START, DONE, and one burst read of RESULT_BLOCK.
// Exit 0 when both gave the same n-2 normals N(2)..N(n-1), 1 otherwise.
#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>

#include <array>
#include <cstdlib>
#include <iostream>
#include <vector>

#include <normgen/ref/line_setup.hpp>
#include <normgen/tlm/normals_tlm_model.hpp>
#include <normgen/tlm/line_setup_writes.hpp>
#include <normgen/tlm/register_map.hpp>

namespace reg = normgen::tlm_model::reg;
namespace control = normgen::tlm_model::control_bits;

struct ExampleInitiator : sc_core::sc_module {
    tlm_utils::simple_initiator_socket<ExampleInitiator> socket{"socket"};
    normgen::ref::LineSetup line;
    bool passed = false;

    ExampleInitiator(sc_core::sc_module_name name, const normgen::ref::LineSetup& l) : sc_module(name), line(l) {
        sc_core::sc_spawn([this] { run(); }, "run");  // a thread (IEEE 1666 sc_spawn, no SC_HAS_PROCESS)
    }

    // One 4-byte access; the target's timing annotation is waited out at once (no decoupling).
    std::uint32_t access(tlm::tlm_command command, std::uint32_t address, std::uint32_t value = 0) {
        unsigned char data[4] = {static_cast<unsigned char>(value), static_cast<unsigned char>(value >> 8),
                                 static_cast<unsigned char>(value >> 16), static_cast<unsigned char>(value >> 24)};
        tlm::tlm_generic_payload tx;
        tx.set_command(command);
        tx.set_address(address);
        tx.set_data_ptr(data);
        tx.set_data_length(4);
        tx.set_streaming_width(4);
        sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
        socket->b_transport(tx, delay);
        if (tx.is_response_error()) SC_REPORT_FATAL("example", tx.get_response_string().c_str());
        if (delay != sc_core::SC_ZERO_TIME) wait(delay);
        return std::uint32_t{data[0]} | std::uint32_t{data[1]} << 8 | std::uint32_t{data[2]} << 16 |
               std::uint32_t{data[3]} << 24;
    }
    void write(std::uint32_t address, std::uint32_t value) { access(tlm::TLM_WRITE_COMMAND, address, value); }
    std::uint32_t read(std::uint32_t address) { return access(tlm::TLM_READ_COMMAND, address); }

    // `count` records of RESULT_BLOCK in one burst: X, Y, Z codes and t, 64-bit little-endian each.
    std::vector<std::array<std::int64_t, 4>> read_block(std::uint32_t count) {
        std::vector<unsigned char> data(count * reg::block_record);
        tlm::tlm_generic_payload tx;
        tx.set_command(tlm::TLM_READ_COMMAND);
        tx.set_address(reg::result_block);
        tx.set_data_ptr(data.data());
        tx.set_data_length(static_cast<unsigned int>(data.size()));
        tx.set_streaming_width(static_cast<unsigned int>(data.size()));
        sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
        socket->b_transport(tx, delay);
        if (tx.is_response_error()) SC_REPORT_FATAL("example", tx.get_response_string().c_str());
        std::vector<std::array<std::int64_t, 4>> records(count);
        for (std::size_t i = 0; i < data.size(); ++i)
            records[i / reg::block_record][i % reg::block_record / 8] |= static_cast<std::int64_t>(data[i])
                                                                         << (8 * (i % 8));
        return records;
    }

    void load_and_start() {
        normgen::tlm_model::write_line_setup(
            line, [this](std::uint32_t offset, std::uint32_t value) { write(offset, value); });
        write(reg::control, control::start);
    }

    void run() {
        sc_core::sc_time start = sc_core::sc_time_stamp();
        load_and_start();
        std::vector<std::array<std::int64_t, 4>> normals;
        while (read(reg::wait_result) != 0) {  // returns when 34 strobes the next normal, or 0 when 35 fell
            normals.push_back({static_cast<std::int32_t>(read(reg::lo(reg::result_base, 0))),
                               static_cast<std::int32_t>(read(reg::lo(reg::result_base, 1))),
                               static_cast<std::int32_t>(read(reg::lo(reg::result_base, 2))), read(reg::result_index)});
            std::cout << "t=" << normals.back()[3] << " at " << sc_core::sc_time_stamp() << ": " << normals.back()[0]
                      << ' ' << normals.back()[1] << ' ' << normals.back()[2] << '\n';
            write(reg::control, control::pop);
        }
        const std::uint32_t strobes = read(reg::done);
        std::cout << strobes << " normals; 35 fell " << (sc_core::sc_time_stamp() - start) << " after START\n";

        start = sc_core::sc_time_stamp();
        load_and_start();
        const std::uint32_t again = read(reg::done);  // stalls until 35 falls; the FIFO holds the line
        const auto burst = read_block(again);
        std::cout << "again: " << burst.size() << " normals in one RESULT_BLOCK read, "
                  << (sc_core::sc_time_stamp() - start) << " after START\n";
        passed = strobes == normals.size() && normals.size() == static_cast<std::size_t>(line.pixels - 2) &&
                 burst == normals;
        sc_core::sc_stop();
    }
};

int sc_main(int, char*[]) {
    const normgen::DeviceConfig config = normgen::DeviceConfig::preset("corrected");
    const normgen::ref::LineSetup line = normgen::ref::setup_line({0, 0, 1}, {1, 0, 0}, 8, config);
    normgen::tlm_model::NormalsTlmModel device("device", config, sc_core::sc_time(100, sc_core::SC_NS));
    ExampleInitiator cpu("cpu", line);
    cpu.socket.bind(device.socket);
    sc_core::sc_start();
    return cpu.passed ? EXIT_SUCCESS : EXIT_FAILURE;
}
