#pragma once
// The per-pixel CSV of `normgen render` (a contract, docs/render.md): `# key=value` header
// lines, then one row per covered pixel, top row first, left to right. New columns are appended
// and csv_version raised.
#include <ostream>

#include <normgen/explore/csv_cells.hpp>
#include <normgen/render/render_image.hpp>

namespace normgen::render {

constexpr int render_csv_version = 1;

using HeaderKeys = explore::HeaderKeys;

void write_render_csv(std::ostream& out, const RenderImage& image, const HeaderKeys& keys);

}  // namespace normgen::render
