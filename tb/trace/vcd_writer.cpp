#include "trace/vcd_writer.hpp"

#include <array>
#include <charconv>
#include <cstring>
#include <ctime>
#include <map>
#include <memory>
#include <sstream>
#include <utility>

namespace normgen::trace {

namespace {
constexpr const char* report_type = "normgen/vcd";
constexpr std::size_t buffer_size = std::size_t{1} << 20;

// SystemC's identifiers: five letters a..z, the trace's index in base 26.
std::string identifier(std::size_t index) {
    std::string id(5, 'a');
    for (int i = 4; i >= 0; --i, index /= 26) id[i] = static_cast<char>('a' + index % 26);
    return id;
}

std::string unit_text(std::uint64_t fs) {
    static const char* const names[] = {"fs", "ps", "ns", "us", "ms", "sec"};
    std::uint64_t step = 1;
    for (const char* name : names) {
        for (const char* digits : {"1", "10", "100"}) {
            if (fs == step) return std::string(digits) + " " + name;
            step *= 10;
        }
    }
    return "";
}

// The scope tree SystemC prints: a scope's own variables in trace order, then its sub-scopes by name.
struct Scope {
    std::vector<std::pair<std::string, std::size_t>> vars;  // leaf name, trace index
    std::map<std::string, std::unique_ptr<Scope>> scopes;

    void add(const std::string& dotted, std::size_t index) {
        Scope* scope = this;
        std::size_t from = 0;
        for (std::size_t dot; (dot = dotted.find('.', from)) != std::string::npos; from = dot + 1) {
            auto& next = scope->scopes[dotted.substr(from, dot - from)];
            if (!next) next = std::make_unique<Scope>();
            scope = next.get();
        }
        scope->vars.emplace_back(dotted.substr(from), index);
    }
};
}  // namespace

VcdWriter::VcdWriter(std::ostream& out) : out_(&out) {
    buffer_.resize(buffer_size);
    sc_core::sc_get_curr_simcontext()->add_trace_file(this);
}

VcdWriter::~VcdWriter() {
    close();
    sc_core::sc_get_curr_simcontext()->remove_trace_file(this);
}

void VcdWriter::close() {
    if (!out_) return;
    if (initialized_ && now_in_units() > units_at_start_) write_time_stamp();  // as SystemC: where the run ended
    flush();
    out_->flush();
    out_ = nullptr;
}

void VcdWriter::trace(const bool& object, const std::string& name) { add(&object, Kind::bit, 1, name); }
void VcdWriter::trace(const long& object, const std::string& name, int width) {
    add(&object, Kind::signed_bus, width, name);
}
void VcdWriter::trace(const unsigned long& object, const std::string& name, int width) {
    add(&object, Kind::unsigned_bus, width, name);
}

unsigned long VcdWriter::value_of(const Trace& t) {
    return t.kind == Kind::bit ? (*static_cast<const bool*>(t.object) ? 1 : 0)
                               : *static_cast<const unsigned long*>(t.object);
}

void VcdWriter::add(const void* object, Kind kind, int width, const std::string& name) {
    if (width < 1 || width > 64) {
        SC_REPORT_ERROR(report_type,
                        ("'" + name + "' has " + std::to_string(width) + " bits, not 1..64: not traced").c_str());
        return;
    }
    if (initialized_) {
        SC_REPORT_ERROR(report_type,
                        ("'" + name + "': no traces can be added once the simulation has started").c_str());
        return;
    }
    const std::string id = identifier(traces_.size());
    traces_.push_back({object, kind, width, 0, name, (width == 1 ? id : " " + id) + "\n", {}});
    traces_.back().old = value_of(traces_.back());
}

void VcdWriter::add_decimal_copies(const std::function<int(const std::string&)>& fraction_of,
                                   const std::string& suffix) {
    if (initialized_) {
        SC_REPORT_ERROR(report_type, "no decimal copies can be added once the simulation has started");
        return;
    }
    const std::size_t buses = traces_.size();
    for (std::size_t i = 0; i < buses; ++i) {
        const Trace bus = traces_[i];  // a copy: push_back may move the vector
        const int fraction = bus.kind == Kind::bit || bus.decimal.fraction > 0 ? 0 : fraction_of(bus.name);
        if (fraction <= 0 || fraction > 63) continue;
        traces_.push_back({bus.object, bus.kind, bus.width, bus.old, bus.name + suffix,
                           " " + identifier(traces_.size()) + "\n", decimal_format(fraction)});
    }
}

void VcdWriter::untraced(const std::string& name) {
    SC_REPORT_ERROR(report_type,
                    ("'" + name + "': normgen's VCD writer traces bool, long and unsigned long only").c_str());
}

void VcdWriter::set_time_unit(double v, sc_core::sc_time_unit tu) {
    const sc_core::sc_time unit(v, tu);
    const auto fs = static_cast<std::uint64_t>(unit.to_seconds() * 1e15 + 0.5);
    if (initialized_ || unit_text(fs).empty() || unit < sc_core::sc_get_time_resolution()) {
        SC_REPORT_ERROR(
            report_type,
            "the time unit must be a power of ten, at least the time resolution, set before the simulation starts");
        return;
    }
    unit_fs_ = fs;
}

void VcdWriter::write_comment(const std::string& comment) {
    put("$comment\n");
    put(comment);
    put("\n$end\n\n");
}

void VcdWriter::delta_cycles(bool flag) {
    if (flag) SC_REPORT_ERROR(report_type, "delta-cycle tracing is not offered");
}

std::uint64_t VcdWriter::now_in_units() const {
    const auto resolution_fs = static_cast<std::uint64_t>(sc_core::sc_get_time_resolution().to_seconds() * 1e15 + 0.5);
    return sc_core::sc_time_stamp().value() / (unit_fs_ / resolution_fs);
}

void VcdWriter::cycle(bool delta_cycle) {
    if (delta_cycle || !out_) return;
    if (!initialized_) {
        write_header();
        return;
    }
    bool stamped = false;
    for (Trace& t : traces_) {
        const unsigned long value = value_of(t);
        if (value == t.old) continue;
        if (!stamped) {
            write_time_stamp();
            stamped = true;
        }
        t.old = value;
        write_value(t);
    }
    if (stamped) put("\n", 1);
}

void VcdWriter::write_header() {
    initialized_ = true;
    if (unit_fs_ == 0)
        unit_fs_ = static_cast<std::uint64_t>(sc_core::sc_get_time_resolution().to_seconds() * 1e15 + 0.5);
    char date[64];
    const std::time_t now = std::time(nullptr);
    std::strftime(date, sizeof date, "%b %d, %Y       %H:%M:%S", std::localtime(&now));
    put("$date\n     " + std::string(date) + "\n$end\n\n");
    put("$version\n " + std::string(sc_core::sc_version()) + "\n$end\n\n");
    put("$timescale\n     " + unit_text(unit_fs_) + "\n$end\n\n");

    Scope top;
    for (std::size_t i = 0; i < traces_.size(); ++i) {
        std::string name = traces_[i].name;
        for (char& c : name) c = c == '[' ? '(' : c == ']' ? ')' : c;  // as SystemC: [] would read as a bit range
        top.add(name, i);
    }
    const auto print = [this](const auto& self, const Scope& scope, const std::string& scope_name) -> void {
        put("$scope module " + scope_name + " $end\n");
        for (const auto& [leaf, index] : scope.vars) {
            const Trace& t = traces_[index];
            const std::string id = identifier(index);
            char line[512];
            const int size = t.decimal.fraction > 0
                                 ? std::snprintf(line, sizeof line, "$var real  % 3d  %s  %s       $end\n", 1,
                                                 id.c_str(), leaf.c_str())
                             : t.width == 1 ? std::snprintf(line, sizeof line, "$var wire  % 3d  %s  %s       $end\n",
                                                            t.width, id.c_str(), leaf.c_str())
                                            : std::snprintf(line, sizeof line, "$var wire  % 3d  %s  %s [%d:0]  $end\n",
                                                            t.width, id.c_str(), leaf.c_str(), t.width - 1);
            put(line, static_cast<std::size_t>(std::min<int>(size, sizeof line - 1)));
        }
        for (const auto& [name, sub] : scope.scopes) self(self, *sub, name);
        put("$upscope $end\n");
    };
    print(print, top, "SystemC");
    put("$enddefinitions  $end\n\n");

    units_at_start_ = now_in_units();
    std::ostringstream comment;  // the seconds as SystemC prints them (ostream's default format)
    comment << "All initial values are dumped below at time " << sc_core::sc_time_stamp().to_seconds()
            << " sec = " << units_at_start_ << " timescale units.";
    write_comment(comment.str());
    put("$dumpvars\n");
    for (Trace& t : traces_) {
        t.old = value_of(t);
        write_value(t);
    }
    put("$end\n\n");
}

// Whether the value fits the width, as a signed or unsigned number.
bool VcdWriter::fits(const Trace& t) {
    const unsigned long u = t.old;
    const int rem = 64 - t.width;
    return t.kind == Kind::bit ||
           (t.kind == Kind::signed_bus ? (static_cast<long>(u << rem) >> rem) == static_cast<long>(u)
                                       : ((u << rem) >> rem) == u);
}

// "1aaaal" for a bit; "b1011 aaaab" for a bus, leading zeros dropped as SystemC does; all x
// when the value does not fit the width; "r0.392 aaaac" for a decimal copy.
void VcdWriter::write_value(const Trace& t) {
    const unsigned long u = t.old;
    const int rem = 64 - t.width;
    const bool fits = VcdWriter::fits(t);
    if (t.decimal.fraction > 0) {  // "r0.3919079 aaaab"
        char text[48] = {'r', 'n', 'a', 'n'};
        const std::size_t size = fits ? 1 + write_decimal(static_cast<long>(u), t.decimal, text + 1) : 4;
        put(text, size);
        put(t.id);
        return;
    }
    if (t.width == 1) {  // a bit, or a one-bit bus: no 'b', no space
        put(!fits ? "x" : (u & 1) ? "1" : "0", 1);
        put(t.id);
        return;
    }
    // All 64 bits through a byte-to-eight-characters table, then the tail from the highest 1 (or "x").
    static const auto table = [] {
        std::array<std::array<char, 8>, 256> t{};
        for (int byte = 0; byte < 256; ++byte)
            for (int b = 0; b < 8; ++b) t[byte][b] = ((byte >> (7 - b)) & 1) ? '1' : '0';
        return t;
    }();
    char bits[65];
    int count = 1;  // characters after the 'b'
    if (fits) {
        const unsigned long value = rem == 0 ? u : u & ((1ul << t.width) - 1);
        for (int byte = 0; byte < 8; ++byte)
            std::memcpy(bits + 1 + 8 * byte, table[(value >> (56 - 8 * byte)) & 0xff].data(), 8);
        count = value == 0 ? 1 : 64 - __builtin_clzl(value);
    } else {
        bits[64] = 'x';
    }
    bits[64 - count] = 'b';
    put(bits + 64 - count, static_cast<std::size_t>(count + 1));
    put(t.id);
}

void VcdWriter::write_time_stamp() {
    char text[24];
    text[0] = '#';
    const auto end = std::to_chars(text + 1, text + sizeof text - 1, now_in_units()).ptr;
    *end = '\n';
    put(text, static_cast<std::size_t>(end + 1 - text));
}

void VcdWriter::put(const char* text, std::size_t size) {
    if (used_ + size > buffer_.size()) flush();
    if (size > buffer_.size()) {
        if (out_) out_->write(text, static_cast<std::streamsize>(size));
        return;
    }
    std::memcpy(buffer_.data() + used_, text, size);
    used_ += size;
}

void VcdWriter::flush() {
    if (out_) out_->write(buffer_.data(), static_cast<std::streamsize>(used_));
    used_ = 0;
}

}  // namespace normgen::trace
