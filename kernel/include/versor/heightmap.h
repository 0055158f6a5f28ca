// OpenSCAD's surface(): a heightmap (a PNG's luminance or a text matrix of
// numbers) as a closed solid.
#pragma once

#include <cstddef>
#include <filesystem>
#include <vector>

#include <versor/mesh.h>
#include <versor/vec.h>

namespace versor {

struct Heightmap {
  std::size_t columns = 0, rows = 0;  // x, y
  std::vector<double> z;              // row by row from y = 0
};

// A PNG (told by its signature): height 100 · luminance (0..1), the image's
// top row at the largest y, `invert` gives 100 - height. Otherwise text: one
// row of numbers a line (spaces, tabs or commas between; '#' starts a
// comment), the first line at y = 0, `invert` negates. At least 2 x 2, at most
// 4 million values. Throws Error(Format) naming the file (and line), Error(Io).
Heightmap read_heightmap(const std::filesystem::path& path, bool invert);

// The solid under the heights: grid points 1 apart (x = column, y = row),
// the top through the heights, the bottom at z = min(0, lowest - 1) as
// OpenSCAD; `center` centres it in x and y; every coordinate is then
// multiplied by `scale` (per axis; nonzero).
Mesh surface_mesh(const Heightmap& h, bool center, Vec3 scale);

}  // namespace versor
