#pragma once
// The ideal slerp along one line, computed once and shared by every arithmetic configuration
// and form measured on that line (it depends on the line only), so the sweep's inner loop does
// no trigonometry.
#include <vector>

#include <normgen/ref/line_setup.hpp>

namespace normgen::explore {

struct IdealNormal {
    double x, y, z;
    double norm2;  // |ideal|^2: 1 within rounding, kept so the angle metric uses no assumption
};

class IdealLine {
public:
    explicit IdealLine(const ref::LineSetup& setup);  // exactly setup.ideal(t), t = 0 .. n-1
    const IdealNormal& operator[](long long t) const { return normals_[static_cast<std::size_t>(t)]; }
    ref::Vec3 vec(long long t) const;
    long long pixels() const { return static_cast<long long>(normals_.size()); }

private:
    std::vector<IdealNormal> normals_;
};

}  // namespace normgen::explore
