#pragma once
// SystemVerilog-style functional coverage, as small as this testbench needs: a covergroup holds
// coverpoints (bins over one sampled value, with ignore and illegal bins, an at_least per
// coverpoint) and crosses of coverpoints (one bin per combination of their ordinary bins).
// Written as UCIS XML by coverage/ucis_xml.hpp; docs/coverage.md is the plan.
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace normgen::coverage {

enum class BinKind { bins, ignore, illegal };  // UCIS "bins", "ignore", "illegal"

struct Bin {
    std::string name;
    BinKind kind = BinKind::bins;
    std::function<bool(double)> contains;
    long long count = 0;
};

class Coverpoint {
public:
    Coverpoint(std::string name, int at_least) : name_(std::move(name)), at_least_(at_least) {}

    // A bin of the values `contains` accepts; bins may overlap (a sample counts in each).
    Coverpoint& bin(std::string name, std::function<bool(double)> contains, BinKind kind = BinKind::bins);
    Coverpoint& value(std::string name, double v, BinKind kind = BinKind::bins);          // v exactly
    Coverpoint& range(std::string name, double lo, double hi, BinKind kind = BinKind::bins);  // [lo, hi]
    Coverpoint& above(std::string name, double lo, BinKind kind = BinKind::bins);         // (lo, inf)
    // One bin per name, bin i holding the value i (an enum's values, in order).
    Coverpoint& enumerated(const std::vector<std::string>& names);

    // Counts `v` in every bin that contains it; returns the indices of the ordinary bins hit.
    std::vector<std::size_t> sample(double v);
    void count(double v);  // the same, for a coverpoint in no cross: nothing allocated (per-edge sampling)

    const std::string& name() const { return name_; }
    int at_least() const { return at_least_; }
    const std::vector<Bin>& bins() const { return bins_; }

private:
    std::string name_;
    int at_least_;
    std::vector<Bin> bins_;
};

struct Cross {
    std::string name;
    std::vector<std::size_t> coverpoints;  // indices into the covergroup's coverpoints
    int at_least = 1;
    std::vector<std::pair<std::string, long long>> bins;  // "<a,b>", in row-major order of the coverpoints' bins
    std::vector<long long> slot;  // row-major combination -> index into bins, -1 for an ignored one
};

class Covergroup {
public:
    explicit Covergroup(std::string name) : name_(std::move(name)) {}

    Coverpoint& coverpoint(const std::string& name, int at_least = 1);
    // Call after the crossed coverpoints have all their bins. `ignore` (SystemVerilog's ignore_bins
    // of a cross) drops the combinations it accepts, given as the coverpoints' bin names.
    using CrossFilter = std::function<bool(const std::vector<std::string>&)>;
    void cross(const std::string& name, const std::vector<std::string>& coverpoints, int at_least = 1,
               const CrossFilter& ignore = {});

    // Samples the named coverpoints with their values and every cross whose coverpoints are all
    // among them. A name the covergroup does not have is a programming error (std::logic_error).
    void sample(std::initializer_list<std::pair<const char*, double>> values);

    const std::string& name() const { return name_; }
    const std::vector<Coverpoint>& coverpoints() const { return coverpoints_; }
    const std::vector<Cross>& crosses() const { return crosses_; }
    // Every illegal bin with a non-zero count, as "covergroup.coverpoint.bin".
    std::vector<std::string> illegal_hits() const;

private:
    std::size_t index_of(const std::string& coverpoint) const;

    std::string name_;
    std::vector<Coverpoint> coverpoints_;
    std::vector<Cross> crosses_;
};

}  // namespace normgen::coverage
