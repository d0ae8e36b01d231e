#pragma once
// The fixed camera: the object turned by a fixed tilt (so the torus shows its hole), then an
// orthographic projection along -z onto a size x size image, scaled so the object fills 90 % of
// it. The viewer looks down -z from +z: larger depth is nearer.
#include <normgen/render/mesh.hpp>

namespace normgen::render {

class View {
public:
    View(const Mesh& mesh, int size);

    ref::Vec3 turn(ref::Vec3 v) const;  // object space to view space (positions and normals alike)
    double screen_x(ref::Vec3 p) const { return 0.5 * size_ + scale_ * (p.x - centre_x_); }  // p in view space
    double screen_y(ref::Vec3 p) const { return 0.5 * size_ - scale_ * (p.y - centre_y_); }  // rows run down
    int size() const { return size_; }

private:
    int size_;
    double scale_ = 1, centre_x_ = 0, centre_y_ = 0;
};

}  // namespace normgen::render
