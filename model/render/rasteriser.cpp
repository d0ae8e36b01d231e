#include <normgen/render/rasteriser.hpp>

#include <algorithm>
#include <array>
#include <cmath>

#include <normgen/render/slerp.hpp>
#include <normgen/render/view.hpp>

namespace normgen::render {

namespace {
// A point on a triangle edge, or a vertex, in screen space with everything interpolated to it.
struct EdgePoint {
    double x, y, depth;
    double u, s;          // surface parameters (for the truth)
    ref::Vec3 normal;     // exact slerp of the vertex normals
    ref::Vec3 linear;     // linear interpolation of the vertex normals, unnormalised
    double gouraud;       // shade, interpolated linearly
};

double lerp(double a, double b, double f) { return a + f * (b - a); }
ref::Vec3 lerp(ref::Vec3 a, ref::Vec3 b, double f) { return a + f * (b - a); }

EdgePoint along(const EdgePoint& a, const EdgePoint& b, double f) {
    return {lerp(a.x, b.x, f),           lerp(a.y, b.y, f),
            lerp(a.depth, b.depth, f),   lerp(a.u, b.u, f),
            lerp(a.s, b.s, f),           slerp(a.normal, b.normal, f),
            lerp(a.linear, b.linear, f), lerp(a.gouraud, b.gouraud, f)};
}

class TriangleRasteriser {
public:
    TriangleRasteriser(const Scene& scene, const View& view, const Phong& phong, const SpanSource& device,
                       RenderImage& image)
        : scene_(scene), view_(view), phong_(phong), device_(device), image_(image) {}

    void draw(const std::array<int, 3>& triangle) {
        std::array<EdgePoint, 3> v;
        std::array<ref::Vec3, 3> p;
        for (int k = 0; k < 3; ++k) {
            const Vertex& vertex = scene_.mesh.vertices[triangle[k]];
            p[k] = view_.turn(vertex.position);
            const ref::Vec3 n = view_.turn(vertex.normal);
            v[k] = {view_.screen_x(p[k]), view_.screen_y(p[k]), p[k].z, vertex.u, vertex.s, n, n, phong_.shade8(n)};
        }
        ++image_.stats.triangles;
        if (ref::cross(p[1] - p[0], p[2] - p[0]).z <= 0) {
            ++image_.stats.culled_triangles;
            return;
        }
        if (nearly_antiparallel(v[0].normal, v[1].normal) || nearly_antiparallel(v[1].normal, v[2].normal) ||
            nearly_antiparallel(v[2].normal, v[0].normal)) {
            ++image_.stats.antiparallel_triangles;
            return;
        }
        std::sort(v.begin(), v.end(), [](const EdgePoint& a, const EdgePoint& b) { return a.y < b.y; });
        const int first_row = std::max(0, static_cast<int>(std::ceil(v[0].y - 0.5)));
        const int end_row = std::min(view_.size(), static_cast<int>(std::ceil(v[2].y - 0.5)));
        for (int row = first_row; row < end_row; ++row) {
            const double y = row + 0.5;
            const EdgePoint on_long = along(v[0], v[2], (y - v[0].y) / (v[2].y - v[0].y));
            const EdgePoint on_short = y < v[1].y ? along(v[0], v[1], (y - v[0].y) / (v[1].y - v[0].y))
                                                  : along(v[1], v[2], (y - v[1].y) / (v[2].y - v[1].y));
            if (on_long.x < on_short.x) draw_span(row, on_long, on_short);
            else draw_span(row, on_short, on_long);
        }
    }

private:
    void draw_span(int row, const EdgePoint& left, const EdgePoint& right) {
        const long long first = static_cast<long long>(std::ceil(left.x - 0.5));
        const long long end = static_cast<long long>(std::ceil(right.x - 0.5));
        const long long n = end - first;
        if (n <= 0) return;
        ++image_.stats.spans;
        // Two edge points can be antiparallel even where no two vertices are (normals 120 degrees
        // apart around a great circle): the device's set-up is undefined, so the span is left out.
        if (nearly_antiparallel(left.normal, right.normal)) {
            ++image_.stats.antiparallel_spans;
            return;
        }
        image_.stats.short_spans += n < 3 ? 1 : 0;
        image_.stats.longest_span = std::max(image_.stats.longest_span, n);
        image_.stats.pixels_drawn += n;
        const auto fraction = [&](long long column) { return (column + 0.5 - left.x) / (right.x - left.x); };
        device_.run(slerp(left.normal, right.normal, fraction(first)),
                    slerp(left.normal, right.normal, fraction(end - 1)), n, normals_);
        for (long long t = 0; t < n; ++t) {
            const long long column = first + t;
            if (column < 0 || column >= view_.size()) continue;
            const EdgePoint at = along(left, right, fraction(column));
            PixelSample& pixel = image_.at(static_cast<int>(column), row);
            if (pixel.covered && pixel.depth >= at.depth) continue;
            const ref::Vec3 exact = normals_.exact[t], device = normals_.device[t];
            pixel.covered = true;
            pixel.depth = at.depth;
            pixel.span_pixels = n;
            pixel.span_t = t;
            pixel.truth = scene_.truth ? phong_.shade8(view_.turn(scene_.truth->normal(at.u, at.s))) : NAN;
            pixel.exact = phong_.shade8(exact);
            pixel.device = phong_.shade8(device);
            pixel.linear_renorm = phong_.shade8(unit(at.linear));
            pixel.gouraud = at.gouraud;
            pixel.err_normal_shade8 = 255.0 * ref::norm(device - exact);
        }
    }

    const Scene& scene_;
    const View& view_;
    const Phong& phong_;
    const SpanSource& device_;
    RenderImage& image_;
    SpanNormals normals_;  // reused by every span
};
}  // namespace

RenderImage rasterise(const Scene& scene, int size, const Phong& phong, const SpanSource& spans) {
    RenderImage image;
    image.size = size;
    image.pixels.resize(static_cast<std::size_t>(size) * size);
    const View view(scene.mesh, size);
    TriangleRasteriser rasteriser(scene, view, phong, spans, image);
    for (const auto& triangle : scene.mesh.triangles) rasteriser.draw(triangle);
    return image;
}

}  // namespace normgen::render
