#include <normgen/render/view.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace normgen::render {

namespace {
constexpr double tilt_about_x_rad = 55 * M_PI / 180;
constexpr double turn_about_z_rad = 15 * M_PI / 180;
constexpr double filled_fraction = 0.9;
}  // namespace

View::View(const Mesh& mesh, int size) : size_(size) {
    double min_x = std::numeric_limits<double>::infinity(), max_x = -min_x, min_y = min_x, max_y = -min_x;
    for (const Vertex& v : mesh.vertices) {
        const ref::Vec3 p = turn(v.position);
        min_x = std::min(min_x, p.x), max_x = std::max(max_x, p.x);
        min_y = std::min(min_y, p.y), max_y = std::max(max_y, p.y);
    }
    centre_x_ = 0.5 * (min_x + max_x);
    centre_y_ = 0.5 * (min_y + max_y);
    scale_ = filled_fraction * size / std::max(max_x - min_x, max_y - min_y);
}

ref::Vec3 View::turn(ref::Vec3 v) const {
    const double cx = std::cos(tilt_about_x_rad), sx = std::sin(tilt_about_x_rad);
    const ref::Vec3 tilted{v.x, cx * v.y - sx * v.z, sx * v.y + cx * v.z};
    const double cz = std::cos(turn_about_z_rad), sz = std::sin(turn_about_z_rad);
    return {cz * tilted.x - sz * tilted.y, sz * tilted.x + cz * tilted.y, tilted.z};
}

}  // namespace normgen::render
