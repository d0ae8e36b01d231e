#include "tests/tlm/probe.hpp"

#include <gtest/gtest.h>

#include <normgen/pin/process.hpp>
#include <normgen/tlm/line_setup_writes.hpp>

namespace normgen::test {

tlm::tlm_response_status Probe::transact(Access& a) {
    unsigned char data[16] = {};
    for (int i = 0; i < 4; ++i) data[i] = static_cast<unsigned char>(a.value >> (8 * i));
    tlm::tlm_generic_payload tx;
    tx.set_command(a.command);
    tx.set_address(a.address);
    tx.set_data_ptr(a.null_data ? nullptr : data);
    tx.set_data_length(a.length);
    tx.set_streaming_width(a.streaming_width);
    tx.set_byte_enable_ptr(a.byte_enables.empty() ? nullptr : a.byte_enables.data());
    tx.set_byte_enable_length(static_cast<unsigned int>(a.byte_enables.size()));
    tx.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
    sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
    socket->b_transport(tx, delay);
    if (delay != sc_core::SC_ZERO_TIME) wait(delay);
    if (a.command == tlm::TLM_READ_COMMAND)
        a.value = std::uint32_t{data[0]} | std::uint32_t{data[1]} << 8 | std::uint32_t{data[2]} << 16 |
                  std::uint32_t{data[3]} << 24;
    return tx.get_response_status();
}

std::uint32_t Probe::read(std::uint32_t address) {
    Access a{tlm::TLM_READ_COMMAND, address};
    EXPECT_EQ(transact(a), tlm::TLM_OK_RESPONSE) << target_name << " read " << address;
    return a.value;
}

tlm::tlm_response_status Probe::write(std::uint32_t address, std::uint32_t value) {
    Access a{tlm::TLM_WRITE_COMMAND, address, value};
    return transact(a);
}

tlm::tlm_response_status Probe::burst(tlm::tlm_command command, sc_dt::uint64 address, std::vector<unsigned char>& data,
                                      unsigned int streaming_width, const std::vector<unsigned char>& enables,
                                      bool null_data) {
    std::vector<unsigned char> be = enables;
    tlm::tlm_generic_payload tx;
    tx.set_command(command);
    tx.set_address(address);
    tx.set_data_ptr(null_data ? nullptr : data.data());
    tx.set_data_length(static_cast<unsigned int>(data.size()));
    tx.set_streaming_width(streaming_width ? streaming_width : static_cast<unsigned int>(data.size()));
    tx.set_byte_enable_ptr(be.empty() ? nullptr : be.data());
    tx.set_byte_enable_length(static_cast<unsigned int>(be.size()));
    tx.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
    sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
    socket->b_transport(tx, delay);
    if (delay != sc_core::SC_ZERO_TIME) wait(delay);
    return tx.get_response_status();
}

unsigned int Probe::debug(tlm::tlm_command command, std::uint32_t address, unsigned char* data, unsigned int length) {
    tlm::tlm_generic_payload tx;
    tx.set_command(command);
    tx.set_address(address);
    tx.set_data_ptr(data);
    tx.set_data_length(length);
    return socket->transport_dbg(tx);
}

std::uint32_t Probe::debug_read(std::uint32_t address) {
    unsigned char d[4] = {};
    EXPECT_EQ(debug(tlm::TLM_READ_COMMAND, address, d, 4), 4u) << target_name;
    return std::uint32_t{d[0]} | std::uint32_t{d[1]} << 8 | std::uint32_t{d[2]} << 16 | std::uint32_t{d[3]} << 24;
}

void Probe::write_line(const ref::LineSetup& s) {
    tlm_model::write_line_setup(s, [this](std::uint32_t offset, std::uint32_t value) { write(offset, value); });
}

namespace {
struct Runner : sc_core::sc_module {
    std::function<void()> body;
    Runner(sc_core::sc_module_name name, std::function<void()> b) : sc_module(name), body(std::move(b)) {
        pin::spawn_thread(*this, &Runner::run, "run");
    }
    void run() {
        body();
        sc_core::sc_stop();
    }
};
}  // namespace

void run_on_both(const DeviceConfig& config, const std::function<void(Probe&)>& body, std::uint64_t fifo_depth,
                 sc_core::sc_time clock_period) {
    sc_core::sc_report_handler::set_actions(sc_core::SC_ERROR, sc_core::SC_DISPLAY | sc_core::SC_LOG);
    sc_core::sc_report_handler::set_actions("/OSCI/SystemC", sc_core::SC_INFO, sc_core::SC_DO_NOTHING);
    tlm_model::NormalsTlmModel model("tlm_model", config, clock_period, {}, fifo_depth);
    tb::PinTransactor pin("pin_transactor", config, clock_period, {}, fifo_depth);
    Probe to_model("to_model", "TLM model"), to_pin("to_pin", "pin transactor");
    to_model.socket.bind(model.socket);
    to_pin.socket.bind(pin.socket);
    Runner runner("runner", [&] {
        body(to_model);
        body(to_pin);
    });
    sc_core::sc_start();
}

}  // namespace normgen::test
