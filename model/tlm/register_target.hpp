#pragma once
// The bus side both TLM targets share: the register map of register_map.hpp behind a
// tlm_utils::simple_target_socket, the base-protocol checks, the input registers, the result
// FIFO with its RESULT_BLOCK burst window, and the sticky status bits. What the device does in time is left to the subclass:
// NormalsTlmModel (model/tlm) computes it, tb::PinTransactor (tb/tlm) drives the pin model.
#include <systemc>
#include <tlm>
#include <tlm_utils/simple_target_socket.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>
#include <string>

#include <normgen/ref/device_config.hpp>
#include <normgen/ref/line_setup.hpp>
#include <normgen/tlm/register_map.hpp>

namespace normgen::tlm_model {

// In the order of a RESULT_BLOCK record (X, Y, Z, t), so that on a little-endian host a burst
// is the FIFO's bytes.
struct ResultEntry {
    std::array<ref::code_t, 3> code{};  // pins 24-26 at 34's rising edge
    long long t = 0;  // pixel index: the first strobe of a line is N(2)
};

// The result FIFO: a vector read from a moving head, so a push is a store and a pop an increment
// (cheaper than a std::deque: docs/performance.md). The read part is dropped when the FIFO
// empties, or compacted once it is most of the storage, so the storage stays within twice the
// largest level.
class ResultFifo {
public:
    bool empty() const { return head_ == entries_.size(); }
    std::size_t size() const { return entries_.size() - head_; }
    const ResultEntry& operator[](std::size_t i) const { return entries_[head_ + i]; }
    const ResultEntry* data() const { return entries_.data() + head_; }  // size() entries
    const ResultEntry& front() const { return entries_[head_]; }
    void push_back(const ResultEntry& e) { entries_.push_back(e); }
    ResultEntry* grow(std::size_t k) {  // k new entries at the back, to be written
        entries_.resize(entries_.size() + k);
        return entries_.data() + entries_.size() - k;
    }
    void pop_front(std::size_t k = 1) {
        head_ += k;
        if (head_ == entries_.size()) {
            clear();
        } else if (head_ >= 1024 && 2 * head_ >= entries_.size()) {
            entries_.erase(entries_.begin(), entries_.begin() + static_cast<std::ptrdiff_t>(head_));
            head_ = 0;
        }
    }
    void clear() {
        entries_.clear();
        head_ = 0;
    }

private:
    std::vector<ResultEntry> entries_;
    std::size_t head_ = 0;
};

// One b_transport as the target answered it, for monitors of the register map (a platform's bus
// tracer; the testbench's coverage): the transaction with its response status set, STATUS after
// it, and whether it was a START the target refused (the sticky START_REFUSED cannot tell a
// second refusal from the first).
struct RegisterAccess {
    const tlm::tlm_generic_payload* tx;
    std::uint32_t status;
    bool start_refused;
};

class RegisterTarget : public sc_core::sc_module {
public:
    tlm_utils::simple_target_socket<RegisterTarget> socket;

    // fifo_depth 0: one whole line of the longest count counter 14 holds (2^K normals).
    RegisterTarget(sc_core::sc_module_name name, const DeviceConfig& config, std::uint64_t fifo_depth);

    const DeviceConfig& config() const { return config_; }
    std::uint64_t fifo_depth() const { return fifo_depth_; }
    std::size_t fifo_level() const { return fifo_.size(); }

    // Every b_transport from then on, whichever initiator made it, is written to `monitor` after
    // the target has answered it (debug transport is not: it changes nothing). Without a monitor
    // no record is made.
    void add_monitor(tlm::tlm_analysis_if<RegisterAccess>& monitor) {
        accesses_.bind(monitor);
        monitored_ = true;
    }

protected:
    // `delay` is the initiator's annotation (access time = sc_time_stamp() + delay); on return it
    // holds the time the access completes (a model annotates, a transactor waits).
    virtual void synchronise(sc_core::sc_time& delay) = 0;  // bring the state to the access time
    virtual bool busy_pin() const = 0;  // pin 35 now
    virtual bool line_active() const = 0;  // a START is accepted and 35 has not fallen
    // Called only while no line is active and 35 = 0; `line` holds the input registers.
    virtual tlm::tlm_response_status start_line(const ref::LineSetup& line, sc_core::sc_time& delay) = 0;
    virtual void reset_device(sc_core::sc_time& delay) = 0;  // the pulse on 33; the base then clears
    virtual void wait_for_result(sc_core::sc_time& delay) = 0;  // until a normal is in the FIFO or the line is over
    virtual void wait_for_idle(sc_core::sc_time& delay) = 0;  // until the line is over
    virtual bool timed_out() const { return false; }
    virtual void synchronise_debug() {}  // debug reads: bring the state up to sc_time_stamp()

    void push_result(const std::array<ref::code_t, 3>& code) {  // a strobe on 34 (FIFO may overflow)
        const long long t = 2 + strobes_++;
        if (fifo_.size() >= fifo_depth_) {
            sticky_ |= status_bits::fifo_overflow;
            return;
        }
        fifo_.push_back({code, t});
    }
    // `count` strobes at once, as many push_result calls would: run(k, consume) hands consume the
    // next k codes. Those that fit are written into the FIFO in place, the rest overflow.
    template <typename Run>
    void push_results(long long count, Run&& run) {
        const std::size_t level = fifo_.size();
        const long long room = level < fifo_depth_ ? static_cast<long long>(fifo_depth_ - level) : 0;
        const long long fit = std::min(count, room);
        ResultEntry* slot = fifo_.grow(static_cast<std::size_t>(fit));
        long long t = 2 + strobes_;
        run(fit, [&slot, &t](const std::array<ref::code_t, 3>& code) { *slot++ = {code, t++}; });
        if (count > fit) {
            run(count - fit, [](const std::array<ref::code_t, 3>&) {});
            sticky_ |= status_bits::fifo_overflow;
        }
        strobes_ += count;
    }
    bool fifo_empty() const { return fifo_.empty(); }

private:
    void b_transport(tlm::tlm_generic_payload& tx, sc_core::sc_time& delay);  // answer(), then the monitors
    void answer(tlm::tlm_generic_payload& tx, sc_core::sc_time& delay);
    unsigned int transport_dbg(tlm::tlm_generic_payload& tx);
    tlm::tlm_response_status check(const tlm::tlm_generic_payload& tx) const;

    std::uint32_t read_register(std::uint32_t address, sc_core::sc_time& delay);
    tlm::tlm_response_status read_block(unsigned char* data, unsigned int length);  // pops length / 32 normals
    bool peek_block(std::uint32_t offset, std::uint32_t& value) const;  // false: no normal there
    tlm::tlm_response_status write_register(std::uint32_t address, std::uint32_t value, sc_core::sc_time& delay);
    std::uint32_t peek(std::uint32_t address) const;  // no side effects (debug, and reads after a stall)
    bool write_input(std::uint32_t address, std::uint32_t value);  // false: not an input register
    std::uint32_t status() const;
    ref::LineSetup line_inputs() const;

    DeviceConfig config_;
    std::uint64_t fifo_depth_;
    // Input registers as written: LO/HI halves; their codes are cut to W (C) bits when used.
    std::array<std::uint64_t, 3> n0_{}, n1_{};
    std::uint64_t cos_ = 0;
    std::uint32_t count_ = 0;
    ResultFifo fifo_;
    long long strobes_ = 0;
    std::uint32_t sticky_ = 0;
    tlm::tlm_analysis_port<RegisterAccess> accesses_{"accesses"};
    bool monitored_ = false;
    bool start_refused_ = false;  // by the access being answered
};

}  // namespace normgen::tlm_model
