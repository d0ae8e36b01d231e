#include "report/vcd_landmarks.hpp"

#include <map>
#include <sstream>
#include <string>

namespace normgen::report {

namespace {
enum class Pin { load, start, strobe, busy };

// "1 ps", "10 ns": the timescale in ps (0 when it is finer than 1 ps or unknown).
std::uint64_t ps_per_unit(const std::string& text) {
    std::istringstream in(text);
    std::uint64_t count = 0;
    std::string unit;
    in >> count;
    in >> unit;
    if (unit.empty()) {  // "1ps"
        const std::size_t digits = text.find_first_not_of("0123456789 \t\n");
        if (digits == std::string::npos) return 0;
        unit = text.substr(digits);
        unit = unit.substr(0, unit.find_first_of(" \t\n"));
    }
    static const std::map<std::string, std::uint64_t> units{
        {"ps", 1}, {"ns", 1000}, {"us", 1000000}, {"ms", 1000000000}};
    const auto it = units.find(unit);
    return it == units.end() ? 0 : count * it->second;
}
}  // namespace

FirstLine first_line_landmarks(std::istream& vcd) {
    FirstLine found;
    std::map<std::string, Pin> pins;  // VCD identifier -> pin
    std::vector<std::string> scope;
    std::uint64_t unit_ps = 1, now = 0;
    bool busy = false;
    std::string word;
    // Header: $scope / $upscope / $var / $timescale, up to $enddefinitions.
    while (vcd >> word && word != "$enddefinitions") {
        if (word == "$scope") {
            std::string kind, name;
            vcd >> kind >> name;
            scope.push_back(name);
        } else if (word == "$upscope") {
            if (!scope.empty()) scope.pop_back();
        } else if (word == "$timescale") {
            std::string text, part;
            while (vcd >> part && part != "$end") text += part + ' ';
            unit_ps = ps_per_unit(text);
            if (unit_ps == 0) return found;
        } else if (word == "$var") {
            std::string type, width, id, name;
            vcd >> type >> width >> id >> name;
            if (scope.size() != 2 || scope[0] != "SystemC" || scope[1] != "device") continue;
            if (name == "pin_27_write_n0" || name == "pin_28_write_n1" || name == "pin_29_write_cos" ||
                name == "pin_30_load_n")
                pins[id] = Pin::load;
            else if (name == "pin_31_start_n") pins[id] = Pin::start;
            else if (name == "pin_34_valid") pins[id] = Pin::strobe;
            else if (name == "pin_35_busy") pins[id] = Pin::busy;
        }
    }
    if (pins.empty()) return found;
    // Value changes: "#T", "0id" / "1id" for the bits, "b... id" for buses (skipped).
    while (vcd >> word) {
        if (word[0] == '#') {
            now = std::stoull(word.substr(1)) * unit_ps;
            continue;
        }
        if (word[0] == 'b' || word[0] == 'r') {
            vcd >> word;
            continue;
        }
        if (word[0] == '$') continue;  // $dumpvars, $end, $comment's words
        const auto it = pins.find(word.substr(1));
        if (it == pins.end()) continue;
        const bool high = word[0] == '1';
        switch (it->second) {
            case Pin::load:
                if (now > 0 && !found.first_load_ps) found.first_load_ps = now;
                break;
            case Pin::start:
                if (now > 0 && !high && !found.start_ps) found.start_ps = now;
                break;
            case Pin::strobe:
                if (high && busy) found.strobes_ps.push_back(now);
                break;
            case Pin::busy:
                if (high) busy = true;
                if (!high && busy) {
                    found.busy_fall_ps = now;
                    return found;
                }
                break;
        }
    }
    return found;
}

}  // namespace normgen::report
