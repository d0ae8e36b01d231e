#include <normgen/tlm/register_target.hpp>

#include <cstddef>
#include <cstring>

#include <normgen/tlm/register_map.hpp>
#include <normgen/tlm/supported_config.hpp>

namespace normgen::tlm_model {

using sc_core::sc_time;
using tlm::tlm_response_status;

namespace {
constexpr std::uint32_t word = 4;

bool in_block(std::uint32_t a, std::uint32_t base) { return a >= base && a < base + 24; }
bool is_result(std::uint32_t a) { return in_block(a, reg::result_base) || a == reg::result_index; }
bool is_input(std::uint32_t a) {
    return in_block(a, reg::n0_base) || in_block(a, reg::n1_base) || a == reg::cos_lo || a == reg::cos_hi ||
           a == reg::count;
}
bool in_window(sc_dt::uint64 a) { return a >= reg::result_block && a < reg::size; }
bool mapped(sc_dt::uint64 a) { return a < reg::registers_end || in_window(a); }
bool readable(std::uint32_t a) { return a != reg::control; }
bool writable(std::uint32_t a) { return a == reg::control || is_input(a); }

// Bits 31:0 (half 0) or 63:32 (half 1) of a 64-bit register.
std::uint32_t half_of(std::uint64_t value, std::uint32_t half) {
    return static_cast<std::uint32_t>(value >> (32 * half));
}
void set_half(std::uint64_t& value, std::uint32_t half, std::uint32_t bits) {
    const unsigned shift = 32 * half;
    value = (value & ~(std::uint64_t{0xFFFFFFFF} << shift)) | (std::uint64_t{bits} << shift);
}

std::uint32_t load_le(const unsigned char* p) {
    return std::uint32_t{p[0]} | std::uint32_t{p[1]} << 8 | std::uint32_t{p[2]} << 16 | std::uint32_t{p[3]} << 24;
}
void store_le(unsigned char* p, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) p[i] = static_cast<unsigned char>(v >> (8 * i));
}
#if !(defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__)
// Bits 31:0 then 63:32, each little-endian: the 64-bit value little-endian (a little-endian host
// copies whole entries instead, read_block).
void store_le64(unsigned char* p, std::uint64_t v) {
    store_le(p, half_of(v, 0));
    store_le(p + 4, half_of(v, 1));
}
#endif
}  // namespace

RegisterTarget::RegisterTarget(sc_core::sc_module_name name, const DeviceConfig& config, std::uint64_t fifo_depth)
    : sc_module(name),
      socket("socket"),
      config_(config),
      fifo_depth_(fifo_depth ? fifo_depth : std::uint64_t{1} << config.counter_width) {
    config_.validate();
    socket.register_b_transport(this, &RegisterTarget::b_transport);
    socket.register_transport_dbg(this, &RegisterTarget::transport_dbg);
}

tlm_response_status RegisterTarget::check(const tlm::tlm_generic_payload& tx) const {
    const sc_dt::uint64 a = tx.get_address();
    const bool block = in_window(a);
    // The window is read from its start only: its records are the FIFO, not memory.
    if (!mapped(a) || a % word || (block && a != reg::result_block)) return tlm::TLM_ADDRESS_ERROR_RESPONSE;
    const auto a32 = static_cast<std::uint32_t>(a);
    if (tx.is_read() ? !readable(a32) : tx.is_write() && (block || !writable(a32)))
        return tlm::TLM_COMMAND_ERROR_RESPONSE;
    if (tx.get_command() == tlm::TLM_IGNORE_COMMAND) return tlm::TLM_OK_RESPONSE;
    if (!tx.get_data_ptr()) return tlm::TLM_GENERIC_ERROR_RESPONSE;
    // One whole register, or whole records of the window, per transaction; no streaming.
    const unsigned int length = tx.get_data_length();
    const bool length_ok =
        block ? length > 0 && length % reg::block_record == 0 && length <= reg::block_size : length == word;
    if (!length_ok || tx.get_streaming_width() < length) return tlm::TLM_BURST_ERROR_RESPONSE;
    if (const unsigned char* be = tx.get_byte_enable_ptr()) {
        const unsigned int be_length = tx.get_byte_enable_length();
        if (be_length == 0) return tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE;
        for (unsigned int i = 0; i < length; ++i)
            if (be[i % be_length] != TLM_BYTE_ENABLED) return tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE;
    }
    return tlm::TLM_OK_RESPONSE;
}

void RegisterTarget::b_transport(tlm::tlm_generic_payload& tx, sc_time& delay) {
    start_refused_ = false;
    answer(tx, delay);
    if (monitored_) accesses_.write({&tx, status(), start_refused_});
}

void RegisterTarget::answer(tlm::tlm_generic_payload& tx, sc_time& delay) {
    tlm_response_status response = check(tx);
    if (response != tlm::TLM_OK_RESPONSE || tx.get_command() == tlm::TLM_IGNORE_COMMAND) {
        tx.set_response_status(response);
        return;
    }
    const auto address = static_cast<std::uint32_t>(tx.get_address());
    synchronise(delay);
    if (address == reg::result_block) response = read_block(tx.get_data_ptr(), tx.get_data_length());
    else if (tx.is_read()) store_le(tx.get_data_ptr(), read_register(address, delay));
    else response = write_register(address, load_le(tx.get_data_ptr()), delay);
    tx.set_response_status(response);
}

unsigned int RegisterTarget::transport_dbg(tlm::tlm_generic_payload& tx) {
    const sc_dt::uint64 address = tx.get_address();
    const unsigned int length = tx.get_data_length();
    unsigned char* data = tx.get_data_ptr();
    if (!data || address % word || length % word || tx.get_byte_enable_ptr()) return 0;
    if (tx.is_read()) synchronise_debug();
    for (unsigned int offset = 0; offset < length; offset += word) {
        const sc_dt::uint64 a = address + offset;
        if (!mapped(a)) return offset;
        const auto a32 = static_cast<std::uint32_t>(a);
        if (tx.is_read()) {
            std::uint32_t value = 0;
            const bool ok = in_window(a) ? peek_block(a32 - reg::result_block, value) : readable(a32);
            if (!ok) return offset;  // in the window: past the FIFO level
            store_le(data + offset, in_window(a) ? value : peek(a32));
        } else if (!tx.is_write() || !write_input(a32, load_le(data + offset))) {
            return offset;  // debug writes reach the input registers only: no commands
        }
    }
    return length;
}

std::uint32_t RegisterTarget::read_register(std::uint32_t a, sc_time& delay) {
    if (a == reg::done) {
        wait_for_idle(delay);
        return static_cast<std::uint32_t>(strobes_);
    }
    if (a == reg::wait_result) {
        if (fifo_.empty() && line_active()) wait_for_result(delay);
        return peek(a);
    }
    if (is_result(a) && fifo_.empty()) {
        sticky_ |= status_bits::fifo_underflow;
        return 0;
    }
    return peek(a);
}

tlm_response_status RegisterTarget::read_block(unsigned char* data, unsigned int length) {
    const std::size_t k = length / reg::block_record;
    if (k > fifo_.size()) {
        sticky_ |= status_bits::fifo_underflow;  // as a RESULT read of an empty FIFO; nothing popped
        return tlm::TLM_GENERIC_ERROR_RESPONSE;
    }
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
    static_assert(sizeof(ResultEntry) == reg::block_record && offsetof(ResultEntry, t) == 24, "a record is an entry");
    if (k > 0) std::memcpy(data, fifo_.data(), k * reg::block_record);
#else
    for (std::size_t i = 0; i < k; ++i, data += reg::block_record) {
        const ResultEntry& e = fifo_[i];
        const std::uint64_t fields[] = {static_cast<std::uint64_t>(e.code[0]), static_cast<std::uint64_t>(e.code[1]),
                                        static_cast<std::uint64_t>(e.code[2]), static_cast<std::uint64_t>(e.t)};
        for (int f = 0; f < 4; ++f) store_le64(data + 8 * f, fields[f]);
    }
#endif
    fifo_.pop_front(k);
    return tlm::TLM_OK_RESPONSE;
}

bool RegisterTarget::peek_block(std::uint32_t offset, std::uint32_t& value) const {
    const std::size_t k = offset / reg::block_record;
    if (k >= fifo_.size()) return false;
    const ResultEntry& e = fifo_[k];
    const std::uint32_t field = offset % reg::block_record / 8;  // 0..2 X, Y, Z; 3 t
    const auto bits = static_cast<std::uint64_t>(field < 3 ? e.code[field] : e.t);
    value = half_of(bits, (offset / word) % 2);
    return true;
}

tlm_response_status RegisterTarget::write_register(std::uint32_t a, std::uint32_t value, sc_time& delay) {
    if (a != reg::control) {
        write_input(a, value);
        return tlm::TLM_OK_RESPONSE;
    }
    // Bits act in the order reset, pop, start (a write of reset|start restarts the line).
    if (value & control_bits::reset) {
        reset_device(delay);
        fifo_.clear();
        sticky_ = 0;
        strobes_ = 0;
    }
    if (value & control_bits::pop) {
        if (fifo_.empty()) sticky_ |= status_bits::fifo_underflow;
        else fifo_.pop_front();
    }
    if (!(value & control_bits::start)) return tlm::TLM_OK_RESPONSE;
    if (line_active() || busy_pin()) {
        sticky_ |= status_bits::start_refused;  // loads while 35 = 1 would corrupt the running line
        start_refused_ = true;
        return tlm::TLM_OK_RESPONSE;
    }
    strobes_ = 0;
    return start_line(line_inputs(), delay);
}

bool RegisterTarget::write_input(std::uint32_t a, std::uint32_t value) {
    const std::uint32_t half = (a / word) % 2;
    if (in_block(a, reg::n0_base)) set_half(n0_[(a - reg::n0_base) / 8], half, value);
    else if (in_block(a, reg::n1_base)) set_half(n1_[(a - reg::n1_base) / 8], half, value);
    else if (a == reg::cos_lo || a == reg::cos_hi) set_half(cos_, a == reg::cos_hi, value);
    else if (a == reg::count) count_ = value;
    else return false;
    return true;
}

ref::LineSetup RegisterTarget::line_inputs() const {
    ref::LineSetup s;
    const int w = config_.arith.width;
    for (int i = 0; i < 3; ++i) {
        s.n0[i] = ref::from_raw(n0_[i], w);
        s.n1[i] = ref::from_raw(n1_[i], w);
    }
    s.cos_code = static_cast<ref::code_t>(cos_ & ref::low_mask(config_.arith.cos_width));
    s.counter = static_cast<long long>(count_ & ref::low_mask(config_.counter_width));
    return s;
}

std::uint32_t RegisterTarget::status() const {
    using namespace status_bits;
    std::uint32_t s = sticky_;
    if (busy_pin()) s |= busy;
    if (line_active()) s |= status_bits::line_active;
    if (!fifo_.empty()) s |= fifo_not_empty;
    if (!unsupported_reason(config_).empty()) s |= config_error;
    if (timed_out()) s |= timeout;
    const std::size_t level = fifo_.size() < 0xFFFF ? fifo_.size() : 0xFFFF;
    return s | static_cast<std::uint32_t>(level) << fifo_level_shift;
}

std::uint32_t RegisterTarget::peek(std::uint32_t a) const {
    const ref::LineSetup in = line_inputs();
    const std::uint32_t half = (a / word) % 2;
    auto code_half = [half](ref::code_t code) { return half_of(static_cast<std::uint64_t>(code), half); };
    if (in_block(a, reg::n0_base)) return code_half(in.n0[(a - reg::n0_base) / 8]);
    if (in_block(a, reg::n1_base)) return code_half(in.n1[(a - reg::n1_base) / 8]);
    if (is_result(a)) {
        if (fifo_.empty()) return 0;
        const ResultEntry& head = fifo_.front();
        if (a == reg::result_index) return static_cast<std::uint32_t>(head.t);
        return code_half(head.code[(a - reg::result_base) / 8]);
    }
    switch (a) {
        case reg::id: return id_value;
        case reg::config_widths:
            return static_cast<std::uint32_t>(config_.arith.width | config_.arith.cos_width << 8 |
                                              config_.counter_width << 16);
        case reg::config_variant: return variant_register(config_);
        case reg::fifo_depth: return fifo_depth_ < 0xFFFFFFFF ? static_cast<std::uint32_t>(fifo_depth_) : 0xFFFFFFFF;
        case reg::status: return status();
        case reg::strobes:
        case reg::done: return static_cast<std::uint32_t>(strobes_);
        case reg::wait_result: return fifo_.size() < 0xFFFFFFFF ? static_cast<std::uint32_t>(fifo_.size()) : 0xFFFFFFFF;
        case reg::cos_lo:
        case reg::cos_hi: return code_half(in.cos_code);
        case reg::count: return static_cast<std::uint32_t>(in.counter);
        default: return 0;
    }
}

}  // namespace normgen::tlm_model
