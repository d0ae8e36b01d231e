#pragma once
// The TLM test sequence: one loosely-timed initiator that runs lines through whichever target
// its socket is bound to (the TLM model or the pin transactor) and records what it saw and
// when. Per line: optional idle gap, the input registers, START, then the normals, then DONE
// (stalls until 35 falls) and STATUS. Optionally decoupled through tlm_utils::tlm_quantumkeeper.
#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/tlm_quantumkeeper.h>

#include <functional>
#include <optional>
#include <vector>

#include <normgen/tlm/register_target.hpp>

namespace normgen::tb {

// How the initiator reads a line's normals.
enum class ReadPath {
    word,   // per normal: WAIT_RESULT (stalls until 34 strobes it), RESULT_INDEX, six words, POP
    block,  // DONE first, then RESULT_BLOCK bursts; a line longer than the FIFO is read by words
};

// "Idle until the local time is offset modulo period": puts a command on a chosen clock phase.
struct Phase {
    sc_core::sc_time period, offset;
};

struct TlmLine {
    ref::LineSetup setup;                         // codes for N0, N1, COS and COUNT
    sc_core::sc_time gap;                         // idle time before the line's register writes
    std::optional<Phase> start_phase;             // then idle until START falls on this phase
    std::optional<sc_core::sc_time> reset_after;  // RESET this long after START instead of reading the line
    std::optional<Phase> reset_phase;             // and on this phase
};

struct TlmNormal {
    tlm_model::ResultEntry entry;
    // When the read that delivered it completed: its 34 edge (word path) or 35's fall (block path).
    sc_core::sc_time time;
};

struct TlmLineOutcome {
    sc_core::sc_time start_time;   // START issued (the pins start moving)
    tlm::tlm_response_status start_response = tlm::TLM_INCOMPLETE_RESPONSE;
    std::vector<TlmNormal> normals;
    sc_core::sc_time done_time;    // DONE completed: 35 fell (or RESET completed)
    std::uint32_t strobes = 0;     // DONE, or STROBES just before the RESET
    std::uint32_t status = 0;      // STATUS at the end
    bool reset = false;
};

class LineInitiator : public sc_core::sc_module {
public:
    tlm_utils::simple_initiator_socket<LineInitiator> socket;

    // quantum: run decoupled with this global quantum (tlm_quantumkeeper); none: synchronise after
    // every transaction.
    explicit LineInitiator(sc_core::sc_module_name name, std::optional<sc_core::sc_time> quantum = std::nullopt,
                           ReadPath path = ReadPath::word);

    void add_line(const TlmLine& line) { lines_.push_back(line); }
    void on_finished(std::function<void()> callback) { on_finished_ = std::move(callback); }
    // Streaming: the normals go to `sink` as they are read (a burst's at once, in order), none is
    // kept in outcomes() (their `normals` stay empty; the rest of each outcome is kept). For long
    // runs (sim_bench).
    using NormalSink = std::function<void(const TlmNormal* normals, std::size_t count)>;
    void stream_normals(NormalSink sink) { sink_ = std::move(sink); }
    bool finished() const { return finished_; }
    const std::vector<TlmLineOutcome>& outcomes() const { return outcomes_; }
    long long bus_errors() const { return bus_errors_; }

private:
    void run();
    void run_line(const TlmLine& line, TlmLineOutcome& out);
    void read_words(TlmLineOutcome& out);
    void read_blocks(std::uint32_t count, TlmLineOutcome& out);
    void keep(const TlmNormal* n, std::size_t count, TlmLineOutcome& out) {  // to the sink, or into the outcome
        if (sink_) sink_(n, count);
        else out.normals.insert(out.normals.end(), n, n + count);
    }
    std::uint32_t read(std::uint32_t address);
    tlm::tlm_response_status write(std::uint32_t address, std::uint32_t value);
    tlm::tlm_response_status access(tlm::tlm_command command, std::uint32_t address, std::uint32_t& value);
    void transport(tlm::tlm_generic_payload& tx);  // b_transport at the local time, then advance
    void advance(sc_core::sc_time delay);   // local time += delay (waits, or lets the quantum keeper decide)
    void advance_to_phase(const std::optional<Phase>& phase);
    sc_core::sc_time now() const;           // the initiator's local time

    bool decoupled_;
    ReadPath path_;
    std::uint64_t fifo_depth_ = 0;  // FIFO_DEPTH and counter 14's width K, read first on the block path
    int counter_width_ = 0;
    std::vector<unsigned char> block_;
    std::vector<TlmNormal> burst_;
    tlm::tlm_generic_payload payload_;  // every transaction's: a new one allocates its extension array
    tlm_utils::tlm_quantumkeeper keeper_;
    std::vector<TlmLine> lines_;
    std::vector<TlmLineOutcome> outcomes_;
    std::function<void()> on_finished_;
    NormalSink sink_;
    bool finished_ = false;
    long long bus_errors_ = 0;
};

}  // namespace normgen::tb
