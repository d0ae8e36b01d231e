#include <normgen/explore/ideal_line.hpp>

namespace normgen::explore {

IdealLine::IdealLine(const ref::LineSetup& setup) {
    normals_.reserve(static_cast<std::size_t>(setup.pixels));
    for (long long t = 0; t < setup.pixels; ++t) {
        const ref::Vec3 v = setup.ideal(t);
        normals_.push_back({v.x, v.y, v.z, ref::dot(v, v)});
    }
}

ref::Vec3 IdealLine::vec(long long t) const {
    const IdealNormal& n = (*this)[t];
    return {n.x, n.y, n.z};
}

}  // namespace normgen::explore
