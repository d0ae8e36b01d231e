#pragma once
// Scanline rasterisation of a mesh with its vertex normals (docs/render.md): back faces culled,
// a depth buffer, pixel centres sampled (top-left rule). Along each triangle edge the normal is
// exact slerp; along each span between two edges the device computes it.
#include <normgen/render/render_image.hpp>
#include <normgen/render/scene.hpp>
#include <normgen/render/shading.hpp>
#include <normgen/render/span_device.hpp>

namespace normgen::render {

RenderImage rasterise(const Scene& scene, int size, const Phong& phong, const SpanSource& spans);

}  // namespace normgen::render
