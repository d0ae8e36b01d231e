#include "tlm/line_initiator.hpp"

#include <algorithm>
#include <cstring>

#include <normgen/tlm/line_timing.hpp>
#include <normgen/pin/process.hpp>
#include <normgen/tlm/line_setup_writes.hpp>
#include <normgen/tlm/register_map.hpp>
#include "coverage/line.hpp"
#include "coverage/tlm.hpp"

namespace normgen::tb {

using sc_core::sc_time;
using sc_core::SC_ZERO_TIME;
namespace reg = tlm_model::reg;

LineInitiator::LineInitiator(sc_core::sc_module_name name, std::optional<sc_time> quantum, ReadPath path)
    : sc_module(name), socket("socket"), decoupled_(quantum.has_value()), path_(path) {
    if (decoupled_) {
        tlm::tlm_global_quantum::instance().set(*quantum);
        keeper_.reset();
    }
    pin::spawn_thread(*this, &LineInitiator::run, "run");
    coverage::sample_tlm_decoupling(decoupled_);
}

sc_time LineInitiator::now() const { return decoupled_ ? keeper_.get_current_time() : sc_core::sc_time_stamp(); }

void LineInitiator::advance(sc_time delay) {
    if (decoupled_) {
        keeper_.inc(delay);
        if (keeper_.need_sync()) keeper_.sync();
    } else if (delay != SC_ZERO_TIME) {
        wait(delay);  // never a zero wait: it would move the initiator a delta past the pins' events
    }
}

void LineInitiator::advance_to_phase(const std::optional<Phase>& phase) {
    if (!phase) return;
    const sc_time::value_type period = phase->period.value();
    const sc_time::value_type past = (now().value() + period - phase->offset.value() % period) % period;
    advance(sc_time::from_value((period - past) % period));
}

tlm::tlm_response_status LineInitiator::access(tlm::tlm_command command, std::uint32_t address, std::uint32_t& value) {
    unsigned char data[4];
    for (int i = 0; i < 4; ++i) data[i] = static_cast<unsigned char>(value >> (8 * i));
    tlm::tlm_generic_payload& tx = payload_;
    tx.set_command(command);
    tx.set_address(address);
    tx.set_data_ptr(data);
    tx.set_data_length(4);
    tx.set_streaming_width(4);
    tx.set_byte_enable_ptr(nullptr);
    transport(tx);
    value = std::uint32_t{data[0]} | std::uint32_t{data[1]} << 8 | std::uint32_t{data[2]} << 16 |
            std::uint32_t{data[3]} << 24;
    return tx.get_response_status();
}

void LineInitiator::transport(tlm::tlm_generic_payload& tx) {
    tx.set_dmi_allowed(false);
    tx.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
    // Decoupled, the transaction starts at the local time and the target returns the local time it
    // ends (a synchronising target has waited and returns 0).
    sc_time delay = decoupled_ ? keeper_.get_local_time() : SC_ZERO_TIME;
    socket->b_transport(tx, delay);
    if (decoupled_) {
        keeper_.set(delay);
        if (keeper_.need_sync()) keeper_.sync();
    } else if (delay != SC_ZERO_TIME) {
        wait(delay);
    }
    if (tx.is_response_error()) {
        ++bus_errors_;
        SC_REPORT_ERROR("normgen/initiator",
                        (tx.get_response_string() + " at address " + std::to_string(tx.get_address())).c_str());
    }
}

std::uint32_t LineInitiator::read(std::uint32_t address) {
    std::uint32_t value = 0;
    access(tlm::TLM_READ_COMMAND, address, value);
    return value;
}

tlm::tlm_response_status LineInitiator::write(std::uint32_t address, std::uint32_t value) {
    return access(tlm::TLM_WRITE_COMMAND, address, value);
}

void LineInitiator::run_line(const TlmLine& line, TlmLineOutcome& out) {
    const ref::LineSetup& s = line.setup;
    coverage::sample_line(s, std::nullopt);
    tlm_model::write_line_setup(s, [this](std::uint32_t offset, std::uint32_t value) { write(offset, value); });
    advance_to_phase(line.start_phase);
    out.start_time = now();
    out.start_response = write(reg::control, tlm_model::control_bits::start);
    if (line.reset_after) {
        advance(*line.reset_after);
        advance_to_phase(line.reset_phase);
        out.strobes = read(reg::strobes);
        write(reg::control, tlm_model::control_bits::reset);
        out.reset = true;
    } else if (path_ == ReadPath::block &&
               tlm_model::strobes_for_count(static_cast<std::uint32_t>(s.counter), counter_width_) <=
                   static_cast<long long>(fifo_depth_)) {
        out.strobes = read(reg::done);  // stalls until 35 falls: the whole line is in the FIFO
        read_blocks(out.strobes, out);
    } else {
        read_words(out);
        out.strobes = read(reg::done);  // stalls until 35 falls
    }
    out.done_time = now();
    out.status = read(reg::status);
}

void LineInitiator::read_words(TlmLineOutcome& out) {
    while (read(reg::wait_result) != 0) {  // stalls until 34 strobes a normal or 35 falls
        TlmNormal n{{{}, read(reg::result_index)}, now()};
        for (int i = 0; i < 3; ++i) {
            const std::uint64_t lo = read(reg::lo(reg::result_base, i));
            const std::uint64_t hi = read(reg::lo(reg::result_base, i) + 4);
            n.entry.code[i] = static_cast<ref::code_t>(lo | hi << 32);
        }
        write(reg::control, tlm_model::control_bits::pop);
        keep(&n, 1, out);
    }
}

void LineInitiator::read_blocks(std::uint32_t count, TlmLineOutcome& out) {
    constexpr std::uint32_t per_burst = reg::block_size / reg::block_record;
    auto field = [](const unsigned char* p) {
        std::uint64_t v = 0;
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
        std::memcpy(&v, p, sizeof v);  // little-endian on the bus and here: one load
#else
        for (int i = 7; i >= 0; --i) v = v << 8 | p[i];
#endif
        return v;
    };
    block_.resize(reg::block_size);
    if (!sink_) out.normals.reserve(out.normals.size() + count);
    for (std::uint32_t got = 0; got < count;) {
        const std::uint32_t k = std::min(count - got, per_burst);
        tlm::tlm_generic_payload& tx = payload_;
        tx.set_command(tlm::TLM_READ_COMMAND);
        tx.set_address(reg::result_block);
        tx.set_data_ptr(block_.data());
        tx.set_data_length(k * reg::block_record);
        tx.set_streaming_width(k * reg::block_record);
        tx.set_byte_enable_ptr(nullptr);
        transport(tx);
        if (tx.is_response_error()) return;
        const sc_time done = now();  // every normal of the burst arrived with it
        burst_.resize(k);
        for (std::uint32_t i = 0; i < k; ++i) {
            const unsigned char* r = block_.data() + i * reg::block_record;
            TlmNormal& n = burst_[i];
            n.entry.t = static_cast<long long>(field(r + 24));
            for (int c = 0; c < 3; ++c) n.entry.code[c] = static_cast<ref::code_t>(field(r + 8 * c));
            n.time = done;
        }
        keep(burst_.data(), k, out);
        got += k;
    }
}

void LineInitiator::run() {
    if (path_ == ReadPath::block) {
        fifo_depth_ = read(reg::fifo_depth);
        counter_width_ = static_cast<int>(read(reg::config_widths) >> 16 & 0xFF);
    }
    outcomes_.reserve(outcomes_.size() + lines_.size());  // no copy of the outcomes kept so far
    for (const TlmLine& line : lines_) {
        advance(line.gap);
        outcomes_.emplace_back();
        run_line(line, outcomes_.back());
    }
    if (decoupled_) keeper_.sync();
    finished_ = true;
    if (on_finished_) on_finished_();
}

}  // namespace normgen::tb
