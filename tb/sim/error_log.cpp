#include "sim/error_log.hpp"

#include <systemc>

namespace normgen::tb {

void ErrorLog::error(const std::string& kind, const std::string& message) {
    ++total_;
    ++counts_[kind];
    report(sc_core::SC_ERROR, kind, message);
}

void ErrorLog::warning(const std::string& kind, const std::string& message) {
    ++warnings_[kind];
    report(sc_core::SC_WARNING, kind, message);
}

void ErrorLog::report(sc_core::sc_severity severity, const std::string& kind, const std::string& message) {
    const long long n = severity == sc_core::SC_ERROR ? counts_[kind] : warnings_[kind];
    const std::string type = "normgen/" + checker_;
    if (n <= shown_)
        sc_core::sc_report_handler::report(severity, type.c_str(), (kind + ": " + message).c_str(), __FILE__, __LINE__);
    else if (n == shown_ + 1)
        SC_REPORT_INFO(type.c_str(), (kind + ": further findings of this kind are counted, not shown").c_str());
}

long long ErrorLog::count(const std::string& kind) const {
    const auto it = counts_.find(kind);
    return it == counts_.end() ? 0 : it->second;
}

long long ErrorLog::warnings(const std::string& kind) const {
    const auto it = warnings_.find(kind);
    return it == warnings_.end() ? 0 : it->second;
}

}  // namespace normgen::tb
