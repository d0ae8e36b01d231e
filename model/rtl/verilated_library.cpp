#include <normgen/rtl/verilated_library.hpp>

#include <dlfcn.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include <normgen/system/child_process.hpp>
#include <normgen/system/temporaries.hpp>

namespace normgen::rtl {

namespace fs = std::filesystem;

namespace {
// Bumped when the glue's ABI or the build recipe changes (3: device.so.sum): old entries are then not reused.
constexpr const char* recipe =
    "normgen-rtl-3 verilator --cc -O3; c++ -std=c++17 -O2 -fPIC -shared, shared runtime objects";
constexpr const char* library_name = "device.so";

LibraryError failure(const std::string& what) { return LibraryError(what); }

std::uint64_t fnv1a(const std::string& text, std::uint64_t h = 14695981039346656037ULL) {
    for (unsigned char c : text) h = (h ^ c) * 1099511628211ULL;
    return h;
}

std::string hex(std::uint64_t v) {
    char buffer[17];
    std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(v));
    return buffer;
}

std::string environment(const char* name) {
    const char* v = std::getenv(name);
    return v ? v : "";
}

bool on_path(const std::string& tool) {
    if (tool.find('/') != std::string::npos) return access(tool.c_str(), X_OK) == 0;
    std::istringstream path(environment("PATH"));
    for (std::string dir; std::getline(path, dir, ':');)
        if (!dir.empty() && access((fs::path(dir) / tool).c_str(), X_OK) == 0) return true;
    return false;
}

// Runs argv with standard output and error appended to `log`, as a child that ends with normgen
// (output::run_child); the exit status, -1 if not started.
int run_logged(const std::vector<std::string>& argv, const fs::path& log) {
    return output::run_child(argv, {log.string(), true});
}

// A private directory for scratch files (never the cache: it may be read-only), gone with it.
class ScratchDirectory {
public:
    ScratchDirectory() {
        std::error_code error;
        std::string pattern = (fs::temp_directory_path(error) / "normgen-rtl-XXXXXX").string();
        if (error || !mkdtemp(pattern.data()))
            throw failure("cannot create a scratch directory in '" + fs::path(pattern).parent_path().string() +
                          "' (set TMPDIR)");
        path_ = pattern;
        slot_ = output::track_scratch_directory(path_.string());
    }
    ~ScratchDirectory() {
        std::error_code error;
        fs::remove_all(path_, error);
        output::untrack_temporary(slot_);
    }
    const fs::path& path() const { return path_; }

private:
    fs::path path_;
    int slot_ = -1;
};

// The first line a command prints (verilator --version, --getenv VERILATOR_ROOT), at most 4096 characters.
std::string first_line_of(const std::vector<std::string>& argv) {
    const ScratchDirectory scratch;
    const fs::path out = scratch.path() / "out";
    if (run_logged(argv, out) != 0) throw failure("'" + argv[0] + " " + argv[1] + "' failed");
    std::ifstream in(out);
    std::string line;
    for (int c; line.size() < 4096 && (c = in.get()) != std::char_traits<char>::eof() && c != '\n';)
        line.push_back(static_cast<char>(c));
    return line;
}

// size and FNV-1a hash of a file, as "SIZE HASH": recorded beside device.so when it is built and
// compared before every dlopen (a truncated library would end the process in SIGBUS).
std::string file_sum(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) return "";
    std::uint64_t h = 14695981039346656037ULL, size = 0;
    std::vector<char> buffer(1 << 16);
    while (in.read(buffer.data(), static_cast<std::streamsize>(buffer.size())) || in.gcount() > 0) {
        const std::size_t n = static_cast<std::size_t>(in.gcount());
        for (std::size_t i = 0; i < n; ++i) h = (h ^ static_cast<unsigned char>(buffer[i])) * 1099511628211ULL;
        size += n;
    }
    return std::to_string(size) + " " + hex(h);
}
constexpr const char* sum_name = "device.so.sum";

std::string recorded_sum(const fs::path& entry) {
    std::ifstream in(entry / sum_name);
    std::string line;
    for (int c; line.size() < 64 && (c = in.get()) != std::char_traits<char>::eof() && c != '\n';)
        line.push_back(static_cast<char>(c));
    return line;
}

bool writable(const fs::path& dir) { return access(dir.c_str(), W_OK) == 0; }

std::string set_cache_hint() { return "set NORMGEN_RTL_CACHE to a writable directory"; }

std::vector<std::string> compiler() {
    std::istringstream words(environment("CXX").empty() ? "c++" : environment("CXX"));
    std::vector<std::string> argv;
    for (std::string w; words >> w;) argv.push_back(w);
    return argv;
}

std::string mask(int width) { return width >= 64 ? "~0ULL" : "0x" + hex((1ULL << width) - 1) + "ULL"; }

// The C-ABI glue for the Verilated top of this configuration.
std::string glue(const DeviceConfig& config, bool coverage) {
    const int w = config.arith.width, c = config.arith.cos_width, k = config.counter_width;
    const auto bits = [&](pin::Carries carries) {
        return carries == pin::Carries::normal  ? w
               : carries == pin::Carries::cos   ? c
               : carries == pin::Carries::count ? k
                                                : 1;
    };
    std::ostringstream s;
    s << "// Generated by normgen (model/rtl/verilated_library.cpp): the C ABI of the Verilated device.\n"
         "#include <cstdint>\n#include \"Vdevice.h\"\n#include \"verilated.h\"\n"
         "#define EXPORT extern \"C\" __attribute__((visibility(\"default\")))\n"
         "namespace {\nstruct Model {\n    VerilatedContext context;\n    Vdevice top{&context, \"device\"};\n};\n"
         "std::int64_t signed_code(std::uint64_t v) {\n"
         "    const std::uint64_t sign = 1ULL << "
      << (w - 1)
      << ";\n"
         "    return static_cast<std::int64_t>((v ^ sign) - sign);\n}\n}  // namespace\n"
         "EXPORT void* normgen_rtl_create() { return new Model; }\n"
         "EXPORT void normgen_rtl_destroy(void* m) {\n    static_cast<Model*>(m)->top.final();\n"
         "    delete static_cast<Model*>(m);\n}\n"
         "EXPORT void normgen_rtl_eval(void* m, const std::uint64_t* in, std::int64_t* out) {\n"
         "    Vdevice& d = static_cast<Model*>(m)->top;\n";
    int in = 0, out = 0;
    for (const pin::PinInfo& p : pin::pin_table)
        if (p.driven_by != pin::DrivenBy::device)
            s << "    d." << p.name << " = in[" << in++ << "] & " << mask(bits(p.carries)) << ";\n";
    s << "    d.eval();\n";
    for (const pin::PinInfo& p : pin::pin_table)
        if (p.driven_by == pin::DrivenBy::device)
            s << "    out[" << out++ << "] = "
              << (p.carries == pin::Carries::wire ? std::string("d.") + p.name
                                                  : std::string("signed_code(d.") + p.name + ")")
              << ";\n";
    s << "}\n";
    if (coverage)
        s << "EXPORT void normgen_rtl_write_coverage(void* m, const char* path) {\n"
             "    static_cast<Model*>(m)->context.coveragep()->write(path);\n}\n";
    return s.str();
}

// The compiler with the flags every object of a library is built with.
std::vector<std::string> compile_command(const std::string& root, const std::string& extra_include) {
    std::vector<std::string> cxx = compiler();
    for (const char* flag : {"-std=c++17", "-O2", "-fPIC", "-fvisibility=hidden", "-pthread"}) cxx.push_back(flag);
    if (!extra_include.empty()) cxx.push_back("-I" + extra_include);
    for (const std::string& include : {root + "/include", root + "/include/vltstd"}) cxx.push_back("-I" + include);
    return cxx;
}

// A build directory while it is built: a signal removes it (and ends the compilers first); a
// failed build keeps it, its build.log named in the message.
class RemovedOnSignal {
public:
    explicit RemovedOnSignal(const fs::path& dir) : slot_(output::track_scratch_directory(dir.string())) {}
    ~RemovedOnSignal() { output::untrack_temporary(slot_); }
    RemovedOnSignal(const RemovedOnSignal&) = delete;
    RemovedOnSignal& operator=(const RemovedOnSignal&) = delete;

private:
    int slot_;
};

// A fresh build directory beside the entries, renamed to `entry` once complete: another process
// that completed the same entry first wins, and this copy goes.
fs::path build_directory(const fs::path& cache) {
    std::string pattern = (cache / ".build-XXXXXX").string();
    if (!mkdtemp(pattern.data()))
        throw failure("cannot create a build directory in the cache '" + cache.string() + "' (" + std::strerror(errno) +
                      "): " + set_cache_hint());
    return pattern;
}
void move_into_place(const fs::path& dir, const fs::path& entry, const char* marker) {
    if (std::rename(dir.c_str(), entry.c_str()) == 0) return;
    std::error_code error;
    fs::remove_all(dir, error);
    if (!fs::exists(entry / marker)) throw failure("cannot move the build into '" + entry.string() + "'");
}

// Verilator's runtime (verilated.cpp, verilated_threads.cpp), compiled once for this Verilator
// and compiler and linked into every library: half of an entry's build time.
fs::path runtime_objects(const fs::path& cache, const std::string& key_text, const std::string& root, bool coverage) {
    const fs::path entry = cache / ("runtime-" + hex(fnv1a(key_text + '\n' + root)));
    if (fs::exists(entry / "verilated_threads.o")) return entry;
    const fs::path dir = build_directory(cache), log = dir / "build.log";
    const RemovedOnSignal removed(dir);
    std::vector<const char*> names{"verilated", "verilated_threads"};
    if (coverage) names.insert(names.begin(), "verilated_cov");  // verilated_threads.o last: the entry's marker
    for (const char* name : names) {
        std::vector<std::string> cxx = compile_command(root, "");
        if (coverage) cxx.push_back("-DVM_COVERAGE=1");
        cxx.insert(cxx.end(),
                   {"-c", root + "/include/" + name + ".cpp", "-o", (dir / (std::string(name) + ".o")).string()});
        if (run_logged(cxx, log) != 0)
            throw failure("compiling the Verilated device failed (" + cxx[0] + ", log: " + log.string() + ")");
    }
    move_into_place(dir, entry, "verilated_threads.o");
    return entry;
}

// Writes the sources into `dir`, Verilates and compiles them, with the runtime, into dir/device.so.
void build(const std::vector<VerilogFile>& files, const std::string& glue_text, const fs::path& dir,
           const std::string& root, const fs::path& runtime, bool coverage) {
    const fs::path log = dir / "build.log";
    std::vector<std::string> verilator{"verilator", "--cc",    "-O3",   "--top-module",        top_module,
                                       "--prefix",  "Vdevice", "-Mdir", (dir / "obj").string()};
    if (coverage) verilator.push_back("--coverage");
    for (const VerilogFile& f : files) {
        if (f.name == "files.f") continue;
        std::ofstream(dir / f.name) << f.text;
    }
    for (const VerilogFile& f : files)
        if (f.name == "files.f") {  // the sources in its order, the top last
            std::istringstream names(f.text);
            for (std::string name; std::getline(names, name);)
                if (!name.empty()) verilator.push_back((dir / name).string());
        }
    std::ofstream(dir / "glue.cpp") << glue_text;
    if (run_logged(verilator, log) != 0)
        throw failure("verilator failed on the generated Verilog (log: " + log.string() + ")");

    std::vector<std::string> cxx = compile_command(root, (dir / "obj").string());
    cxx.insert(cxx.end(), {"-shared", "-Wl,-Bsymbolic"});
    if (coverage) cxx.push_back("-DVM_COVERAGE=1");
    std::vector<std::string> sources;
    for (const auto& entry : fs::directory_iterator(dir / "obj"))
        if (entry.path().extension() == ".cpp") sources.push_back(entry.path().string());
    std::sort(sources.begin(), sources.end());
    sources.push_back((dir / "glue.cpp").string());
    sources.push_back((runtime / "verilated.o").string());
    sources.push_back((runtime / "verilated_threads.o").string());
    if (coverage) sources.push_back((runtime / "verilated_cov.o").string());
    cxx.insert(cxx.end(), sources.begin(), sources.end());
    cxx.insert(cxx.end(), {"-o", (dir / library_name).string()});
    if (run_logged(cxx, log) != 0)
        throw failure("compiling the Verilated device failed (" + cxx[0] + ", log: " + log.string() + ")");
    std::ofstream sum(dir / sum_name);
    sum << file_sum(dir / library_name) << '\n';
    if (!sum.flush()) throw failure("cannot write '" + (dir / sum_name).string() + "'");
}
}  // namespace

fs::path rtl_cache_directory() {
    if (!environment("NORMGEN_RTL_CACHE").empty()) return environment("NORMGEN_RTL_CACHE");
    if (!environment("XDG_CACHE_HOME").empty()) return fs::path(environment("XDG_CACHE_HOME")) / "normgen" / "rtl";
    if (environment("HOME").empty()) throw failure("no cache directory: set NORMGEN_RTL_CACHE (or HOME)");
    return fs::path(environment("HOME")) / ".cache" / "normgen" / "rtl";
}

fs::path verilated_library(const std::vector<VerilogFile>& files, const DeviceConfig& config, bool coverage) {
    if (!on_path("verilator")) throw failure("verilator not found on PATH (tools/setup.sh installs it)");
    const std::vector<std::string> cxx = compiler();
    if (!on_path(cxx.front())) throw failure("C++ compiler '" + cxx.front() + "' not found (set CXX)");
    const fs::path cache = rtl_cache_directory();
    std::error_code error;
    fs::create_directories(cache, error);
    if (error)
        throw failure("cannot create the cache directory '" + cache.string() + "': " + error.message() + ": " +
                      set_cache_hint());

    const std::string version = first_line_of({"verilator", "--version"});
    const std::string glue_text = glue(config, coverage);
    const std::string tools =
        std::string(recipe) + (coverage ? " --coverage" : "") + '\n' + version + '\n' + environment("CXX");
    std::uint64_t key = fnv1a(tools + '\n' + glue_text);
    for (const VerilogFile& f : files) key = fnv1a(f.name + '\n' + f.text, key);
    const fs::path entry = cache / hex(key), library = entry / library_name;
    if (fs::exists(library)) {
        const std::string recorded = recorded_sum(entry), found = file_sum(library);
        if (!recorded.empty() && recorded == found) return library;
        if (!writable(cache))
            throw failure("the cache entry '" + library.string() + "' is damaged (size and hash " + found +
                          ", built as " + (recorded.empty() ? "unrecorded" : recorded) +
                          ") and the cache is not writable: remove the entry, or " + set_cache_hint());
        // Rebuilt below: the damaged entry is moved aside first (a rename onto an empty directory).
        const fs::path aside = build_directory(cache);
        if (std::rename(entry.c_str(), aside.c_str()) != 0 && fs::exists(library))
            throw failure("cannot replace the damaged cache entry '" + entry.string() + "': " + std::strerror(errno));
        fs::remove_all(aside, error);
    } else if (!writable(cache)) {
        throw failure("the cache directory '" + cache.string() +
                      "' is not writable and holds no entry for this "
                      "configuration: " +
                      set_cache_hint());
    }

    // A first use waits for verilator and the compiler: say so rather than sit silent.
    std::cerr << "normgen: building the Verilated device (first use of this configuration, about 15 s) into "
              << entry.string() << '\n';  // std::cerr is unit-buffered: shown before the wait
    const std::string root = first_line_of({"verilator", "--getenv", "VERILATOR_ROOT"});
    const fs::path runtime = runtime_objects(cache, tools, root, coverage);
    const fs::path dir = build_directory(cache);
    const RemovedOnSignal removed(dir);
    build(files, glue_text, dir, root, runtime, coverage);
    move_into_place(dir, entry, library_name);
    return library;
}

VerilatedModel::VerilatedModel(const fs::path& library) {
    library_ = dlopen(library.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!library_) throw failure(std::string("cannot load the Verilated device: ") + dlerror());
    auto create = reinterpret_cast<void* (*)()>(dlsym(library_, "normgen_rtl_create"));
    eval_ = reinterpret_cast<decltype(eval_)>(dlsym(library_, "normgen_rtl_eval"));
    destroy_ = reinterpret_cast<decltype(destroy_)>(dlsym(library_, "normgen_rtl_destroy"));
    if (!create || !eval_ || !destroy_) {
        dlclose(library_);
        throw failure("'" + library.string() + "' lacks the normgen_rtl_* functions");
    }
    write_coverage_ = reinterpret_cast<decltype(write_coverage_)>(dlsym(library_, "normgen_rtl_write_coverage"));
    instance_ = create();
}

bool VerilatedModel::write_coverage(const std::string& path) const {
    if (!write_coverage_) return false;
    write_coverage_(instance_, path.c_str());
    return true;
}

VerilatedModel::~VerilatedModel() {
    if (instance_) destroy_(instance_);
    if (library_) dlclose(library_);
}

}  // namespace normgen::rtl
