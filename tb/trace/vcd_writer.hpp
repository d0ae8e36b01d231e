#pragma once
// A VCD writer for the testbench's traces: the same file, byte for byte, as SystemC 2.3.4's
// sc_create_vcd_trace_file writes (header, identifiers, scopes from dotted names, $dumpvars, one
// "#time" block per time step with a change), apart from the $date line. SystemC's writer
// formats every changed value through sprintf and a stringstream a time step, which made a VCD
// cost 5-7x the run (docs/performance.md); this one formats bits into one buffer and writes it
// to a stream in large blocks. The stream's owner checks the writes (an AtomicFile's does).
//
// It traces what the model carries: bool, the 64-bit buses (long) and counts (unsigned long) at
// a given width; any other type is a reported error. Delta-cycle tracing is not offered. Beside a
// fixed-point bus it can trace a decimal copy, a real variable (trace/decimal_copy.hpp): GTKWave
// shows it short; the bus keeps the raw code.
#include <systemc>

#include <cstdint>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "trace/decimal_copy.hpp"

namespace normgen::trace {

class VcdWriter : public sc_core::sc_trace_file {
public:
    // Writes into `out`, which must outlive it.
    explicit VcdWriter(std::ostream& out);
    ~VcdWriter() override;  // close() if not before
    VcdWriter(const VcdWriter&) = delete;
    VcdWriter& operator=(const VcdWriter&) = delete;

    // The last time stamp (where the run ended, as SystemC writes it) and every line into the
    // stream, flushed; nothing is written after.
    void close();

    void trace(const bool& object, const std::string& name) override;
    void trace(const long& object, const std::string& name, int width) override;
    void trace(const unsigned long& object, const std::string& name, int width) override;
    // Beside every bus traced so far whose fraction_of(name) is f > 0: a real variable
    // `name + suffix` holding decimal_text(code, f), written whenever the bus changes (nan when
    // the code does not fit the bus, where the bus shows x).
    void add_decimal_copies(const std::function<int(const std::string& name)>& fraction_of, const std::string& suffix);
    void set_time_unit(double v, sc_core::sc_time_unit tu) override;
    void write_comment(const std::string& comment) override;
    void delta_cycles(bool flag) override;

    // Every other type of sc_trace_file: an error report, not traced.
#define NORMGEN_UNTRACED_A(tp) \
    void trace(const tp&, const std::string& name) override { untraced(name); }
#define NORMGEN_UNTRACED_B(tp) \
    void trace(const tp&, const std::string& name, int) override { untraced(name); }
    NORMGEN_UNTRACED_A(sc_core::sc_event)
    NORMGEN_UNTRACED_A(sc_core::sc_time)
    NORMGEN_UNTRACED_A(sc_dt::sc_bit)
    NORMGEN_UNTRACED_A(sc_dt::sc_logic)
    NORMGEN_UNTRACED_B(unsigned char)
    NORMGEN_UNTRACED_B(unsigned short)
    NORMGEN_UNTRACED_B(unsigned int)
    NORMGEN_UNTRACED_B(char)
    NORMGEN_UNTRACED_B(short)
    NORMGEN_UNTRACED_B(int)
    NORMGEN_UNTRACED_B(sc_dt::int64)
    NORMGEN_UNTRACED_B(sc_dt::uint64)
    NORMGEN_UNTRACED_A(float)
    NORMGEN_UNTRACED_A(double)
    NORMGEN_UNTRACED_A(sc_dt::sc_int_base)
    NORMGEN_UNTRACED_A(sc_dt::sc_uint_base)
    NORMGEN_UNTRACED_A(sc_dt::sc_signed)
    NORMGEN_UNTRACED_A(sc_dt::sc_unsigned)
    NORMGEN_UNTRACED_A(sc_dt::sc_fxval)
    NORMGEN_UNTRACED_A(sc_dt::sc_fxval_fast)
    NORMGEN_UNTRACED_A(sc_dt::sc_fxnum)
    NORMGEN_UNTRACED_A(sc_dt::sc_fxnum_fast)
    NORMGEN_UNTRACED_A(sc_dt::sc_bv_base)
    NORMGEN_UNTRACED_A(sc_dt::sc_lv_base)
#undef NORMGEN_UNTRACED_A
#undef NORMGEN_UNTRACED_B
    void trace(const unsigned int&, const std::string& name, const char**) override { untraced(name); }

protected:
    void cycle(bool delta_cycle) override;

private:
    // One traced value: where it lives, its last written value and its VCD line's tail.
    enum class Kind { bit, signed_bus, unsigned_bus };
    struct Trace {
        const void* object;
        Kind kind;
        int width;
        unsigned long old;
        std::string name;  // the dotted name as given
        std::string id;    // " aaaab\n" for buses and decimal copies, "aaaab\n" for bits
        DecimalFormat decimal;  // fraction > 0: the decimal copy of the bus at `object`
    };

    void add(const void* object, Kind kind, int width, const std::string& name);
    static unsigned long value_of(const Trace& t);
    void untraced(const std::string& name);
    void write_header();
    void write_value(const Trace& t);
    static bool fits(const Trace& t);
    void write_time_stamp();
    std::uint64_t now_in_units() const;
    void put(const char* text, std::size_t size);
    void put(const std::string& text) { put(text.data(), text.size()); }
    void flush();

    std::ostream* out_;  // null once closed
    bool initialized_ = false;
    std::uint64_t unit_fs_ = 0;       // 0: not set, the time resolution
    std::uint64_t units_at_start_ = 0;
    std::vector<Trace> traces_;
    std::vector<char> buffer_;  // written when full and at close()
    std::size_t used_ = 0;
};

}  // namespace normgen::trace
