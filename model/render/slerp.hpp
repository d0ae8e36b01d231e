#pragma once
// Exact spherical interpolation in double: the renderer's edges, and the reference its spans are
// measured against.
#include <normgen/ref/vec3.hpp>

namespace normgen::render {

// Unit a and b closer to 180 degrees apart than ref::antiparallel_limit_rad: the great circle
// through them is undefined (and so is the device's line set-up).
bool nearly_antiparallel(ref::Vec3 a, ref::Vec3 b);

// The point a fraction f of the way from unit a to unit b along the great circle (f in [0, 1]).
ref::Vec3 slerp(ref::Vec3 a, ref::Vec3 b, double f);

ref::Vec3 unit(ref::Vec3 v);  // v / |v|; v non-zero

}  // namespace normgen::render
