#include "report/gtkw_writer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>

#include "trace/bus_format.hpp"

namespace normgen::report {

namespace {
// GTKWave trace flags (the TR_* bits of gtkwave's analyzer.h).
constexpr std::uint64_t tr_dec = 1u << 2, tr_bin = 1u << 3, tr_rjustify = 1u << 5, tr_blank = 1u << 9,
                        tr_signed = 1u << 10, tr_analog_step = 1u << 15, tr_analog_blank_stretch = 1u << 17,
                        tr_grp_begin = 1u << 23, tr_grp_end = 1u << 24;
// Analog traces get this many extra rows of height.
constexpr int analog_rows = 4;
// Window layout written below; the zoom fits the run into the wave pane that remains (about 800
// pixels, measured under GTKWave 3.3.118).
constexpr int window_width = 1600, sst_width = 200, signals_width = 440, wave_pane_px = 760;
// GTKWave draws 2^-zoom time units in a frame of 200 pixels (calczoom's pixelsperframe).
constexpr double pixels_per_frame = 200;

// The names device_trace.cpp gives, under the VCD's top scope "SystemC", each shown under an
// alias that says which patent block and quantity it is (without dots: GTKWave would show only
// what follows the last one).
class Session {
public:
    explicit Session(const DeviceConfig& c) : config_(c) {}
    void group(const std::string& name) {  // open: a closed group reads as empty at first sight
        flags(tr_grp_begin | tr_blank);
        text_ << '-' << name << '\n';
    }
    void end_group(const std::string& name) {
        flags(tr_grp_end | tr_blank);
        text_ << '-' << name << '\n';
    }
    void wire(const std::string& name, const std::string& alias) {
        flags(tr_bin | tr_rjustify);
        trace(name, alias);
    }
    // A fixed-point bus as its decimal copy (GTKWave prints a real as %.16g, so the copy's few
    // decimals; its own fixed-point shift would print all 16 digits), a count in decimal.
    void bus(const std::string& name, const std::string& alias, int width, bool analog = false) {
        const trace::BusFormat f = trace::bus_format("device." + name, config_);
        if (f.fraction > 0) {
            flags(tr_rjustify | (analog ? tr_analog_step : 0));  // GTKWave adds its real flag itself
            trace(name + trace::decimal_copy_suffix, alias);
        } else {
            code(name, alias, width, analog);
        }
        if (!analog) return;
        flags(tr_analog_blank_stretch);
        for (int i = 0; i < analog_rows; ++i) text_ << "-\n";
    }
    // The bus's raw code in decimal, for a bit-accurate reading.
    void code(const std::string& name, const std::string& alias, int width, bool analog = false) {
        flags(tr_dec | tr_rjustify | (trace::bus_format("device." + name, config_).is_signed ? tr_signed : 0) |
              (analog ? tr_analog_step : 0));
        trace(name + '[' + std::to_string(width - 1) + ":0]", alias);
    }
    void slice(char axis, int first_number, int pin_n0, int pin_out);
    std::string str() const { return text_.str(); }

private:
    void trace(const std::string& name, const std::string& alias) {
        text_ << "+{" << alias << "} SystemC.device." << name << '\n';
    }
    void flags(std::uint64_t f) {
        if (f != last_flags_) text_ << '@' << std::hex << f << std::dec << '\n';
        last_flags_ = f;
    }
    const DeviceConfig& config_;
    std::ostringstream text_;
    std::uint64_t last_flags_ = 0;
};

// A slice of Fig. 1: adder (first_number), multiplier (+1), register N(t-1) (+2, Fig. 3: mux 44,
// AND 45, register 46), register N(t) (+3, Fig. 4: mux 47, AND 48, register 49).
void Session::slice(char axis, int first, int pin_n0, int pin_out) {
    const int w = config_.arith.width;
    const auto number = [](int n) { return std::to_string(n); };
    const std::string scope = std::string("slice_") + axis + ".";
    const std::string prev = number(first + 2), cur = number(first + 3), mul = number(first + 1);
    const std::string reg_prev = scope + "register_" + prev, reg_cur = scope + "register_" + cur;
    const std::string x = std::string(" ") + axis;
    const std::string upper(1, static_cast<char>(axis - 'a' + 'A'));
    group(upper + " slice: adder " + number(first) + ", multiplier " + mul + ", registers " + prev + "/" + cur);
    bus("pin_" + number(pin_n0) + "_" + axis + "_n0", number(pin_n0) + " N(0)" + x, w);
    bus("pin_" + number(pin_n0 + 1) + "_" + axis + "_n1", number(pin_n0 + 1) + " N(1)" + x, w);
    bus(reg_prev + ".mux_44.out", "mux 44 of " + prev, w);
    wire(reg_prev + ".and_45.out", "AND 45 of " + prev + " (write)");
    bus(reg_prev + ".register_46.stored", "register 46 of " + prev + ": N(t-1)" + x, w);
    bus(reg_prev + ".out_n", "register " + prev + " /Q: ~N(t-1)" + x, w);
    bus(reg_cur + ".mux_47.out", "mux 47 of " + cur, w);
    wire(reg_cur + ".and_48.out", "AND 48 of " + cur + " (write)");
    bus(reg_cur + ".register_49.stored", "register 49 of " + cur + ": N(t)" + x, w);
    bus(reg_cur + ".out", "register " + cur + " Q: N(t)" + x, w);
    bus(scope + "shift_wiring_" + mul + ".out", "x2 wiring: 2 N(t)" + x, w + 1);
    bus(scope + "multiplier_" + mul + ".out", "multiplier " + mul + ": 2 cos phi N(t)" + x, w);
    bus("pin_" + number(pin_out) + "_" + axis, number(pin_out) + " adder " + number(first) + ": N(t+1)" + x, w);
    end_group(upper + " slice");
}

double zoom_to_fit(std::uint64_t span_ps) {
    return span_ps == 0 ? 0.0 : -std::log2(static_cast<double>(span_ps) / wave_pane_px * pixels_per_frame);
}
}  // namespace

TimeWindow opening_window(const FirstLine& first, std::uint64_t end_ps, GtkwView view) {
    if (view == GtkwView::whole || !first.start_ps) return {0, end_ps};
    const std::uint64_t begin = std::min(first.first_load_ps.value_or(*first.start_ps), *first.start_ps);
    const std::vector<std::uint64_t>& strobes = first.strobes_ps;
    std::uint64_t end = strobes.size() >= 4 ? strobes[3] : strobes.empty() ? *first.start_ps : strobes.back();
    // Past the last strobe shown by one strobe period (or by a tenth of the view before any).
    const std::uint64_t period = strobes.size() >= 2 ? strobes[1] - strobes[0] : (end - begin) / 10 + 1;
    end += period;
    // 35's fall joins the view when it comes within half the view again.
    if (first.busy_fall_ps && *first.busy_fall_ps >= end && *first.busy_fall_ps - begin <= (end - begin) * 3 / 2)
        end = *first.busy_fall_ps + period / 2;
    const std::uint64_t margin = (end - begin) / 20;
    return {begin > margin ? begin - margin : 0, std::min(end + margin, std::max(end_ps, begin + 1))};
}

namespace {
bool ends_in(const std::string& name, const char* suffix) {
    const std::size_t n = std::char_traits<char>::length(suffix);
    return name.size() > n && name.compare(name.size() - n, n, suffix) == 0;
}
}  // namespace

std::string vcd_path_for(const std::string& vcd_option) {
    if (ends_in(vcd_option, ".vcd") || ends_in(vcd_option, ".fst")) return vcd_option;
    return vcd_option + ".vcd";
}

std::string gtkw_path_for(const std::string& vcd_path) {
    std::string base = vcd_path;
    if (ends_in(base, ".vcd") || ends_in(base, ".fst")) base.resize(base.size() - 4);
    return base + ".gtkw";
}

std::string gtkw_session(const std::string& vcd_path, const DeviceConfig& config, std::uint64_t end_ps,
                         TracedSignals traced, const FirstLine& first, GtkwView view) {
    const bool blocks = traced == TracedSignals::pins_and_blocks;
    const std::string vcd = vcd_path_for(vcd_path);
    const int w = config.arith.width, k = config.counter_width;
    Session s(config);
    s.group("Pins 31-35 (Fig. 1: Start, clock, reset, data valid, End)");
    s.wire("pin_33_reset_n", "33 initial reset (low)");
    s.wire("pin_31_start_n", "31 Start (low)");
    s.wire("pin_32_clock", "32 clock");
    s.wire("pin_35_busy", "35 End (1 = busy)");
    s.wire("pin_34_valid", "34 data valid");
    s.end_group("Pins 31-35");
    s.group("Load pins 22, 23, 27-30");
    s.wire("pin_27_write_n0", "27 write N(0)");
    s.wire("pin_28_write_n1", "28 write N(1)");
    s.wire("pin_29_write_cos", "29 write cos phi");
    s.wire("pin_30_load_n", "30 load counter 14 (low)");
    s.bus("pin_22_cos", "22 cos phi", config.arith.cos_width);
    s.bus("pin_23_count", "23 pixel count", k);
    s.end_group("Load pins");
    if (blocks) {
        s.group("Control unit 15 (Fig. 2) and counter 14");
        s.wire("control_unit_15.and_38.out", "AND 38: reset of flip-flop 39");
        s.wire("control_unit_15.dff_39.q", "flip-flop 39 Q");
        s.wire("control_unit_15.inverter_40.out", "inverter 40: clock of flip-flop 41");
        s.wire("pin_35_busy", "35 flip-flop 41 Q (End)");
        s.wire("pin_34_valid", "34 AND 42 (data valid)");
        s.wire("net_36", "36 inverter 43 (write)");
        s.wire("net_37", "37 borrow of counter 14");
        s.bus("counter_14.count", "counter 14 count", k);
        s.end_group("Control unit 15");
        s.group("Register 13 (cos phi)");
        s.bus("register_13.out", "register 13 Q: cos phi", config.arith.cos_width);
        s.end_group("Register 13");
    }
    s.group("Outputs 24-26");
    s.bus("pin_24_x", "24 N(t+1) x", w);
    s.bus("pin_25_y", "25 N(t+1) y", w);
    s.bus("pin_26_z", "26 N(t+1) z", w);
    s.end_group("Outputs 24-26");
    s.group("Outputs 24-26, analog");
    s.bus("pin_24_x", "24 N(t+1) x analog", w, true);
    s.bus("pin_25_y", "25 N(t+1) y analog", w, true);
    s.bus("pin_26_z", "26 N(t+1) z analog", w, true);
    s.end_group("Outputs 24-26, analog");
    if (blocks) {
        s.slice('x', 1, 16, 24);
        s.slice('y', 5, 18, 25);
        s.slice('z', 9, 20, 26);
    } else {
        s.group("Load pins 16-21: N(0), N(1)");
        for (int axis = 0; axis < 3; ++axis) {
            const std::string a(1, static_cast<char>('x' + axis)), n0 = std::to_string(16 + 2 * axis);
            const std::string n1 = std::to_string(17 + 2 * axis);
            s.bus("pin_" + n0 + "_" + a + "_n0", n0 + " N(0) " + a, w);
            s.bus("pin_" + n1 + "_" + a + "_n1", n1 + " N(1) " + a, w);
        }
        s.end_group("Load pins 16-21");
    }
    s.group("Codes (raw, bit-accurate): pins 16-26" + std::string(blocks ? ", register 13" : ""));
    for (int axis = 0; axis < 3; ++axis) {
        const std::string a(1, static_cast<char>('x' + axis)), n0 = std::to_string(16 + 2 * axis);
        const std::string n1 = std::to_string(17 + 2 * axis);
        s.code("pin_" + n0 + "_" + a + "_n0", n0 + " N(0) " + a + " code", w);
        s.code("pin_" + n1 + "_" + a + "_n1", n1 + " N(1) " + a + " code", w);
    }
    s.code("pin_22_cos", "22 cos phi code", config.arith.cos_width);
    if (blocks) s.code("register_13.out", "register 13 Q: cos phi code", config.arith.cos_width);
    for (int axis = 0; axis < 3; ++axis) {
        const std::string a(1, static_cast<char>('x' + axis)), pin = std::to_string(24 + axis);
        s.code("pin_" + pin + "_" + a, pin + " N(t+1) " + a + " code", w);
    }
    s.end_group("Codes");

    const TimeWindow window = opening_window(first, end_ps, view);
    const auto marker = [](const std::optional<std::uint64_t>& t) {
        return t ? std::to_string(*t) : std::string("-1");
    };
    std::ostringstream out;
    out << "[*] GTKWave save file written by normgen run (docs/timing.md)\n"
        << "[dumpfile] \"" << vcd << "\"\n"
        << "[savefile] \"" << gtkw_path_for(vcd_path) << "\"\n"
        << "[timestart] " << window.begin_ps << "\n"
        << "[size] " << window_width << " 1000\n"
        << "[pos] -1 -1\n"
        // The zoom, the primary marker (at Start), then the 26 named markers A-Z (A at 35's fall).
        << '*' << std::fixed << zoom_to_fit(window.end_ps - window.begin_ps) << std::defaultfloat << ' '
        << marker(first.start_ps) << ' ' << marker(first.busy_fall_ps);
    for (int i = 1; i < 26; ++i) out << " -1";
    out << "\n[treeopen] SystemC.\n"
        << "[treeopen] SystemC.device.\n"
        << "[sst_width] " << sst_width << "\n"
        << "[signals_width] " << signals_width << "\n"
        << "[sst_expanded] 1\n"
        << s.str() << "[pattern_trace] 1\n[pattern_trace] 0\n";
    return out.str();
}

}  // namespace normgen::report
