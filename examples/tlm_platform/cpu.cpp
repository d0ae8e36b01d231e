#include "cpu.hpp"

#include <iostream>

#include <normgen/ref/line_setup.hpp>
#include <normgen/ref/reference_line.hpp>
#include <normgen/tlm/line_setup_writes.hpp>
#include <normgen/tlm/register_map.hpp>

#include "bus.hpp"

namespace reg = normgen::tlm_model::reg;
namespace control = normgen::tlm_model::control_bits;

Cpu::Cpu(sc_core::sc_module_name name, const normgen::DeviceConfig& config, std::vector<LineRequest> lines,
         bool print_csv)
    : sc_module(name), config_(config), lines_(std::move(lines)), print_csv_(print_csv) {
    sc_core::sc_spawn([this] { run(); }, "run");
}

void Cpu::transport(tlm::tlm_command command, std::uint64_t address, unsigned char* data, unsigned length) {
    tlm::tlm_generic_payload tx;
    tx.set_command(command);
    tx.set_address(address);
    tx.set_data_ptr(data);
    tx.set_data_length(length);
    tx.set_streaming_width(length);
    sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
    socket->b_transport(tx, delay);
    if (tx.is_response_error()) SC_REPORT_FATAL("cpu", tx.get_response_string().c_str());
    wait(delay);  // no temporal decoupling: each access's annotated time is waited out
}

void Cpu::write_word(std::uint64_t address, std::uint32_t value) {
    unsigned char data[4];
    for (int i = 0; i < 4; ++i) data[i] = static_cast<unsigned char>(value >> (8 * i));
    transport(tlm::TLM_WRITE_COMMAND, address, data, 4);
}

std::uint32_t Cpu::read_word(std::uint64_t address) {
    unsigned char data[4] = {};
    transport(tlm::TLM_READ_COMMAND, address, data, 4);
    return std::uint32_t{data[0]} | std::uint32_t{data[1]} << 8 | std::uint32_t{data[2]} << 16 |
           std::uint32_t{data[3]} << 24;
}

bool Cpu::draw(const LineRequest& request, std::uint64_t ram_address) {
    const normgen::ref::LineSetup line = normgen::ref::setup_line(request.na, request.nb, request.pixels, config_);
    const std::uint64_t device = Bus::normgen_base;
    normgen::tlm_model::write_line_setup(
        line, [&](std::uint32_t offset, std::uint32_t value) { write_word(device + offset, value); });
    write_word(device + reg::control, control::start);

    const std::uint32_t strobes = read_word(device + reg::done);  // stalls until pin 35 falls
    std::vector<unsigned char> block(strobes * reg::block_record);
    transport(tlm::TLM_READ_COMMAND, device + reg::result_block, block.data(), static_cast<unsigned>(block.size()));
    transport(tlm::TLM_WRITE_COMMAND, ram_address, block.data(), static_cast<unsigned>(block.size()));

    std::vector<unsigned char> stored(block.size());
    transport(tlm::TLM_READ_COMMAND, ram_address, stored.data(), static_cast<unsigned>(stored.size()));
    auto field = [&](std::size_t record, int index) {  // 64-bit little-endian
        std::uint64_t value = 0;
        for (int i = 7; i >= 0; --i) value = value << 8 | stored[record * reg::block_record + 8 * index + i];
        return static_cast<std::int64_t>(value);
    };
    if (print_csv_ && ram_address == Bus::ram_base) {
        std::cout << "t,x_code,y_code,z_code\n";
        for (std::size_t i = 0; i < strobes; ++i)
            std::cout << field(i, 3) << ',' << field(i, 0) << ',' << field(i, 1) << ',' << field(i, 2) << '\n';
    }
    const long long expected_count = config_.variant.strobes_per_line(line.pixels);
    const auto expected = normgen::ref::reference_line(line, config_.arith, expected_count);
    long long mismatches = strobes == static_cast<std::uint32_t>(expected_count) ? 0 : 1;
    for (std::size_t i = 0; i < expected.size() && i < strobes; ++i)
        for (int axis = 0; axis < 3; ++axis) mismatches += field(i, axis) != expected[i].code[axis];
    std::cout << "line of " << line.pixels << " pixels: " << strobes << " normals at RAM 0x" << std::hex << ram_address
              << std::dec << ", " << (mismatches ? "DIFFERENT from" : "equal to") << " normgen::ref ("
              << sc_core::sc_time_stamp() << ")\n";
    return mismatches == 0;
}

void Cpu::run() {
    if (read_word(Bus::normgen_base + reg::id) != normgen::tlm_model::id_value)
        SC_REPORT_FATAL("cpu", "no normgen at its window");
    bool all = true;
    std::uint64_t ram = Bus::ram_base;
    for (const LineRequest& request : lines_) {
        all = draw(request, ram) && all;
        ram += 0x1000;
    }
    passed_ = all;
    sc_core::sc_stop();
}
