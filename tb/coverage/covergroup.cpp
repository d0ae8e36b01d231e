#include "coverage/covergroup.hpp"

#include <stdexcept>

namespace normgen::coverage {

Coverpoint& Coverpoint::bin(std::string name, std::function<bool(double)> contains, BinKind kind) {
    bins_.push_back({std::move(name), kind, std::move(contains), 0});
    return *this;
}

Coverpoint& Coverpoint::value(std::string name, double v, BinKind kind) {
    return bin(std::move(name), [v](double x) { return x == v; }, kind);
}

Coverpoint& Coverpoint::range(std::string name, double lo, double hi, BinKind kind) {
    return bin(std::move(name), [lo, hi](double x) { return x >= lo && x <= hi; }, kind);
}

Coverpoint& Coverpoint::above(std::string name, double lo, BinKind kind) {
    return bin(std::move(name), [lo](double x) { return x > lo; }, kind);
}

Coverpoint& Coverpoint::enumerated(const std::vector<std::string>& names) {
    for (std::size_t i = 0; i < names.size(); ++i) value(names[i], static_cast<double>(i));
    return *this;
}

void Coverpoint::count(double v) {
    bool ignored = false;
    for (const Bin& b : bins_)
        if (b.kind == BinKind::ignore && b.contains(v)) ignored = true;
    for (Bin& b : bins_)
        if ((b.kind != BinKind::bins || !ignored) && b.contains(v)) ++b.count;
}

std::vector<std::size_t> Coverpoint::sample(double v) {
    std::vector<std::size_t> hit;
    bool ignored = false;
    for (const Bin& b : bins_)
        if (b.kind == BinKind::ignore && b.contains(v)) ignored = true;
    // An ignored value counts in its ignore bin only, as in SystemVerilog; an illegal one everywhere it falls.
    std::size_t ordinary = 0;
    for (Bin& b : bins_) {
        const bool in = b.contains(v);
        if (b.kind == BinKind::bins) {
            if (in && !ignored) {
                ++b.count;
                hit.push_back(ordinary);
            }
            ++ordinary;
        } else if (in) {
            ++b.count;
        }
    }
    return hit;
}

Coverpoint& Covergroup::coverpoint(const std::string& name, int at_least) {
    coverpoints_.emplace_back(name, at_least);
    return coverpoints_.back();
}

std::size_t Covergroup::index_of(const std::string& coverpoint) const {
    for (std::size_t i = 0; i < coverpoints_.size(); ++i)
        if (coverpoints_[i].name() == coverpoint) return i;
    throw std::logic_error("covergroup " + name_ + " has no coverpoint " + coverpoint);
}

void Covergroup::cross(const std::string& name, const std::vector<std::string>& coverpoints, int at_least,
                       const CrossFilter& ignore) {
    Cross c{name, {}, at_least, {}, {}};
    std::vector<std::vector<std::string>> names;
    for (const std::string& cp : coverpoints) {
        c.coverpoints.push_back(index_of(cp));
        names.emplace_back();
        for (const Bin& b : coverpoints_[c.coverpoints.back()].bins())
            if (b.kind == BinKind::bins) names.back().push_back(b.name);
    }
    std::vector<std::vector<std::string>> rows{{}};
    for (const auto& axis : names) {
        std::vector<std::vector<std::string>> next;
        for (const auto& prefix : rows)
            for (const std::string& n : axis) {
                next.push_back(prefix);
                next.back().push_back(n);
            }
        rows = std::move(next);
    }
    for (const auto& r : rows) {
        if (ignore && ignore(r)) {
            c.slot.push_back(-1);
            continue;
        }
        std::string label;
        for (const std::string& n : r) label += (label.empty() ? "" : ",") + n;
        c.slot.push_back(static_cast<long long>(c.bins.size()));
        c.bins.emplace_back("<" + label + ">", 0);
    }
    crosses_.push_back(std::move(c));
}

void Covergroup::sample(std::initializer_list<std::pair<const char*, double>> values) {
    if (crosses_.empty()) {
        for (const auto& [name, v] : values) coverpoints_[index_of(name)].count(v);
        return;
    }
    std::vector<std::vector<std::size_t>> hits(coverpoints_.size());
    std::vector<bool> sampled(coverpoints_.size(), false);
    for (const auto& [name, v] : values) {
        const std::size_t i = index_of(name);
        hits[i] = coverpoints_[i].sample(v);
        sampled[i] = true;
    }
    for (Cross& c : crosses_) {
        bool all = true;
        for (std::size_t cp : c.coverpoints) all = all && sampled[cp];
        if (!all) continue;
        // Every combination of the bins hit, as a row-major index over the coverpoints' ordinary bins.
        std::vector<std::size_t> flat{0};
        for (std::size_t cp : c.coverpoints) {
            std::size_t size = 0;
            for (const Bin& b : coverpoints_[cp].bins()) size += b.kind == BinKind::bins;
            std::vector<std::size_t> next;
            for (std::size_t f : flat)
                for (std::size_t h : hits[cp]) next.push_back(f * size + h);
            flat = std::move(next);
        }
        for (std::size_t f : flat)
            if (c.slot[f] >= 0) ++c.bins[static_cast<std::size_t>(c.slot[f])].second;
    }
}

std::vector<std::string> Covergroup::illegal_hits() const {
    std::vector<std::string> out;
    for (const Coverpoint& cp : coverpoints_)
        for (const Bin& b : cp.bins())
            if (b.kind == BinKind::illegal && b.count > 0) out.push_back(name_ + "." + cp.name() + "." + b.name);
    return out;
}

}  // namespace normgen::coverage
