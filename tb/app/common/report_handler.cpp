#include "app/common/report_handler.hpp"

#include <systemc>

#include <iostream>
#include <string>

#include "output/one_line.hpp"

namespace normgen::tb {

namespace {
const char* severity_name(sc_core::sc_severity s) {
    switch (s) {
        case sc_core::SC_INFO: return "Info";
        case sc_core::SC_WARNING: return "Warning";
        case sc_core::SC_ERROR: return "Error";
        default: return "Fatal";
    }
}

void print_report(const sc_core::sc_report& r, const sc_core::sc_actions& actions) {
    if (actions & sc_core::SC_DISPLAY) {
        std::string line = std::string(severity_name(r.get_severity())) + ": " + r.get_msg_type() + ": " + r.get_msg();
        if (sc_core::sc_is_running()) {
            line += std::string(" (at ") + r.get_time().to_string();
            if (r.get_process_name() && *r.get_process_name()) line += std::string(" in ") + r.get_process_name();
            line += ")";
        }
        std::cerr << output::one_line(line) << '\n';
    }
    // Logging, stopping, throwing and aborting stay SystemC's.
    sc_core::sc_report_handler::default_handler(r, actions & ~sc_core::SC_DISPLAY);
}
}  // namespace

void install_report_handler() { sc_core::sc_report_handler::set_handler(print_report); }

}  // namespace normgen::tb
