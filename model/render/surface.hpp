#pragma once
// Procedural surfaces of revolution: a profile curve (radius r(s), height h(s)) turned about the
// y axis. Each has an analytic unit normal at every parameter point: the truth the rendered
// normals are measured against (docs/render.md).
#include <functional>
#include <string>

#include <normgen/ref/vec3.hpp>

namespace normgen::render {

struct ProfilePoint {
    double r, h;    // radius from the axis and height
    double dr, dh;  // their derivatives along the profile parameter
};

class SurfaceOfRevolution {
public:
    // Profile over s in [s_begin, s_end], running so that the normal below points outward.
    SurfaceOfRevolution(std::string name, std::function<ProfilePoint(double)> profile, double s_begin, double s_end);

    const std::string& name() const { return name_; }
    double s_begin() const { return s_begin_; }
    double s_end() const { return s_end_; }

    // u in [0, 2 pi) turns about the axis.
    ref::Vec3 position(double u, double s) const;
    // Unit normal (h' cos u, -r', h' sin u) / |(r', h')|: the direction of dP/ds x dP/du, which
    // stays defined at the poles (r = 0), where it is the axis.
    ref::Vec3 normal(double u, double s) const;

private:
    std::string name_;
    std::function<ProfilePoint(double)> profile_;
    double s_begin_, s_end_;
};

SurfaceOfRevolution make_sphere();  // unit sphere
SurfaceOfRevolution make_torus();   // ring radius 0.7, tube radius 0.3
SurfaceOfRevolution make_bulb();    // a pear-shaped bulb, closed at both poles

}  // namespace normgen::render
