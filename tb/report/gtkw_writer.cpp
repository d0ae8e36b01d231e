#include "gtkw_writer.hpp"

#include <sstream>

namespace normgen::report {

namespace {
// GTKWave trace flags (gtkwave's TR_* bits): right-justified binary, decimal, signed, groups.
constexpr unsigned flag_binary = 0x28, flag_decimal = 0x24, flag_signed_decimal = 0x424;
constexpr unsigned flag_group_open = 0x800200, flag_group_closed = 0xC00200, flag_group_end = 0x1000200;

// The names device_trace.cpp gives, under the VCD's top scope "SystemC".
class Session {
public:
    explicit Session(const DeviceConfig& c) : config_(c) {}
    void group(const std::string& name, bool open) {
        flags(open ? flag_group_open : flag_group_closed);
        text_ << '-' << name << '\n';
    }
    void end_group(const std::string& name) {
        flags(flag_group_end);
        text_ << '-' << name << '\n';
    }
    void wire(const std::string& name) {
        flags(flag_binary);
        text_ << "SystemC.device." << name << '\n';
    }
    void bus(const std::string& name, int width, bool is_signed) {
        flags(is_signed ? flag_signed_decimal : flag_decimal);
        text_ << "SystemC.device." << name << '[' << width - 1 << ":0]\n";
    }
    void slice(char axis, int first_number, int pin_n0, int pin_out);
    std::string str() const { return text_.str(); }

private:
    void flags(unsigned f) {
        if (f != last_flags_) text_ << '@' << std::hex << f << std::dec << '\n';
        last_flags_ = f;
    }
    const DeviceConfig& config_;
    std::ostringstream text_;
    unsigned last_flags_ = 0;
};

// A slice of Fig. 1: adder (first_number), multiplier (+1), register N(t-1) (+2, Fig. 3),
// register N(t) (+3, Fig. 4).
void Session::slice(char axis, int first, int pin_n0, int pin_out) {
    const int w = config_.arith.width;
    const std::string scope = std::string("slice_") + axis + ".";
    const std::string reg_prev = scope + "register_" + std::to_string(first + 2);
    const std::string reg_cur = scope + "register_" + std::to_string(first + 3);
    const std::string upper(1, static_cast<char>(axis - 'a' + 'A'));
    group(upper + " slice: adder " + std::to_string(first) + ", multiplier " + std::to_string(first + 1) +
              ", registers " + std::to_string(first + 2) + "/" + std::to_string(first + 3),
          axis == 'x');
    bus("pin_" + std::to_string(pin_n0) + "_" + axis + "_n0", w, true);
    bus("pin_" + std::to_string(pin_n0 + 1) + "_" + axis + "_n1", w, true);
    bus(reg_prev + ".mux_44.out", w, true);
    wire(reg_prev + ".and_45.out");
    bus(reg_prev + ".register_46.stored", w, true);
    bus(reg_prev + ".out_n", w, true);
    bus(reg_cur + ".mux_47.out", w, true);
    wire(reg_cur + ".and_48.out");
    bus(reg_cur + ".register_49.stored", w, true);
    bus(reg_cur + ".out", w, true);
    bus(scope + "shift_wiring_" + std::to_string(first + 1) + ".out", w + 1, true);
    bus(scope + "multiplier_" + std::to_string(first + 1) + ".out", w, true);
    bus("pin_" + std::to_string(pin_out) + "_" + axis, w, true);
    end_group(upper + " slice");
}
}  // namespace

std::string vcd_path_for(const std::string& vcd_option) {
    if (vcd_option.size() > 4 && vcd_option.compare(vcd_option.size() - 4, 4, ".vcd") == 0) return vcd_option;
    return vcd_option + ".vcd";
}

std::string gtkw_path_for(const std::string& vcd_path) {
    std::string base = vcd_path;
    if (base.size() > 4 && base.compare(base.size() - 4, 4, ".vcd") == 0) base.resize(base.size() - 4);
    return base + ".gtkw";
}

std::string gtkw_session(const std::string& vcd_path, const DeviceConfig& config) {
    const std::string vcd = vcd_path_for(vcd_path);
    Session s(config);
    s.group("Pins 31-35 (Fig. 1: Start, clock, reset, data valid, End)", true);
    for (const char* pin : {"pin_33_reset_n", "pin_31_start_n", "pin_32_clock", "pin_35_busy", "pin_34_valid"})
        s.wire(pin);
    s.end_group("Pins 31-35");
    s.group("Load pins 22, 23, 27-30", true);
    for (const char* pin : {"pin_27_write_n0", "pin_28_write_n1", "pin_29_write_cos", "pin_30_load_n"}) s.wire(pin);
    s.bus("pin_22_cos", config.arith.cos_width, false);
    s.bus("pin_23_count", config.counter_width, false);
    s.end_group("Load pins");
    s.group("Control unit 15 (Fig. 2) and counter 14", true);
    s.wire("control_unit_15.and_38.out");
    s.wire("control_unit_15.dff_39.q");
    s.wire("control_unit_15.inverter_40.out");
    s.wire("pin_35_busy");
    s.wire("pin_34_valid");
    s.wire("net_36");
    s.wire("net_37");
    s.bus("counter_14.count", config.counter_width, false);
    s.end_group("Control unit 15");
    s.group("Register 13 (cos phi)", false);
    s.bus("register_13.out", config.arith.cos_width, false);
    s.end_group("Register 13");
    s.group("Outputs 24-26", true);
    for (const char* pin : {"pin_24_x", "pin_25_y", "pin_26_z"}) s.bus(pin, config.arith.width, true);
    s.end_group("Outputs 24-26");
    s.slice('x', 1, 16, 24);
    s.slice('y', 5, 18, 25);
    s.slice('z', 9, 20, 26);

    std::ostringstream out;
    out << "[*] GTKWave save file written by normgen run (docs/timing.md)\n"
        << "[dumpfile] \"" << vcd << "\"\n"
        << "[savefile] \"" << gtkw_path_for(vcd_path) << "\"\n"
        << "[timestart] 0\n"
        << "[size] 1600 1000\n"
        << "[pos] -1 -1\n"
        << "[treeopen] SystemC.\n"
        << "[treeopen] SystemC.device.\n"
        << "[sst_expanded] 1\n"
        << "[signals_width] 420\n"
        << s.str() << "[pattern_trace] 1\n[pattern_trace] 0\n";
    return out.str();
}

}  // namespace normgen::report
