#include "coverage/model.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "coverage/configuration.hpp"
#include "coverage/handshake.hpp"
#include "coverage/line.hpp"
#include "coverage/misuse.hpp"
#include "coverage/timing.hpp"
#include "coverage/tlm.hpp"
#include "coverage/ucis_xml.hpp"

namespace normgen::coverage {

Model::Model()
    : line(make_line()),
      configuration(make_configuration()),
      handshake(make_handshake()),
      misuse(make_misuse()),
      tlm(make_tlm()),
      timing(make_timing()) {}

namespace {
const char* coverage_dir() {
    const char* d = std::getenv("NORMGEN_COVERAGE_DIR");
    return d && *d ? d : nullptr;
}

bool& activated() {
    static bool on = coverage_dir() != nullptr;
    return on;
}

std::string& command_database() {
    static std::string path;
    return path;
}

// DIR/<program>-<FNV-1a of the command line and working directory>.xml: a test run again
// replaces its own database instead of adding one.
std::filesystem::path database_in(const char* dir) {
    const std::string cmd = command_line();
    std::error_code ec;
    const std::string key = cmd + '\n' + std::filesystem::current_path(ec).string();
    unsigned long long h = 1469598103934665603ULL;
    for (unsigned char c : key) h = (h ^ c) * 1099511628211ULL;
    std::string program = cmd.substr(0, cmd.find(' '));
    program = std::filesystem::path(program).filename().string();
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", h);
    return std::filesystem::path(dir) / (program + "-" + hex + ".xml");
}

void write_at_exit() {
    const char* dir = coverage_dir();
    std::error_code ec;
    // Open to every user, as /tmp is: tests run some normgen processes as an unprivileged user.
    if (std::filesystem::create_directories(dir, ec))
        std::filesystem::permissions(dir, std::filesystem::perms::all | std::filesystem::perms::sticky_bit, ec);
    const std::filesystem::path path = database_in(dir);
    // Under test, a process's output and exit status are what its test checks: a database it
    // cannot write (a run as an unprivileged user into a directory it may not create) is lost
    // without a word. The directory is created open to all users, so that is rare.
    write_ucis_file(model(), path.string(), command_line());
}
}  // namespace

bool active() { return activated(); }

void activate(const std::string& database) {
    activated() = true;
    command_database() = database;
    model();
}

void mark_failed() {
    if (active()) model().passed = false;
}

std::string verilator_coverage_file() {
    const std::string& db = command_database();
    if (!db.empty()) {
        const bool xml = db.size() > 4 && db.compare(db.size() - 4, 4, ".xml") == 0;
        return (xml ? db.substr(0, db.size() - 4) : db) + "-verilator.dat";
    }
    return "";
}

Model& model() {
    // Never destroyed: the exit handler writes it after static destructors may have run.
    static Model* m = [] {
        auto* built = new Model;
        if (coverage_dir()) std::atexit(write_at_exit);
        return built;
    }();
    return *m;
}

std::string command_line() {
    std::ifstream in("/proc/self/cmdline", std::ios::binary);
    std::string raw((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    while (!raw.empty() && raw.back() == '\0') raw.pop_back();
    for (char& c : raw)
        if (c == '\0') c = ' ';
    return raw;
}

}  // namespace normgen::coverage
