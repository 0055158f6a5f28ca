// read_heightmap() and surface_mesh(): OpenSCAD's surface() from a PNG
// (libpng's simplified reader) or a text matrix.
#include <versor/error.h>
#include <versor/heightmap.h>

#include <png.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "io/io_util.h"

namespace versor {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t kMaxSamples = 4'000'000;  // 2000 x 2000: 16 million triangles

Heightmap read_png(const std::string& bytes, const std::string& name, bool invert) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&image, bytes.data(), bytes.size())) {
    fail(ErrorCode::Format, name + ": not a readable PNG (" + image.message + ")");
  }
  if (static_cast<std::size_t>(image.width) * image.height > kMaxSamples) {
    png_image_free(&image);
    fail(ErrorCode::Limit, name + ": " + std::to_string(image.width) + " x " +
                               std::to_string(image.height) +
                               " pixels is more than surface() takes (4 million)");
  }
  image.format = PNG_FORMAT_GRAY;  // luminance, 0..255
  std::vector<png_byte> gray(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, gray.data(), 0, nullptr)) {
    fail(ErrorCode::Format, name + ": a broken PNG (" + image.message + ")");
  }
  Heightmap h;
  h.columns = image.width;
  h.rows = image.height;
  h.z.resize(gray.size());
  // The image's top row is the far edge (largest y), so it reads upright from above.
  for (std::size_t r = 0; r < h.rows; ++r) {
    for (std::size_t c = 0; c < h.columns; ++c) {
      const double v = 100.0 * gray[r * h.columns + c] / 255.0;
      h.z[(h.rows - 1 - r) * h.columns + c] = invert ? 100.0 - v : v;
    }
  }
  return h;
}

Heightmap read_dat(const std::string& text, const std::string& name, bool invert) {
  Heightmap h;
  std::size_t line = 0, pos = 0;
  while (pos < text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    std::string_view l(text.data() + pos, end - pos);
    pos = end + 1;
    ++line;
    if (const auto hash = l.find('#'); hash != std::string_view::npos) l = l.substr(0, hash);
    std::size_t count = 0;
    std::size_t i = 0;
    while (true) {
      while (i < l.size() && (l[i] == ' ' || l[i] == '\t' || l[i] == '\r' || l[i] == ',')) ++i;
      if (i >= l.size()) break;
      std::size_t j = i;
      while (j < l.size() && l[j] != ' ' && l[j] != '\t' && l[j] != '\r' && l[j] != ',') ++j;
      const double v = io_detail::coordinate<double>(l.substr(i, j - i), name, line);
      if (std::fabs(v) > 1e9) io_detail::line_error(name, line, "a height beyond 1e9");
      h.z.push_back(invert ? -v : v);
      if (h.z.size() > kMaxSamples)
        io_detail::line_error(name, line, "more than 4 million heights", ErrorCode::Limit);
      ++count;
      i = j;
    }
    if (count == 0) continue;
    if (h.columns == 0) h.columns = count;
    if (count != h.columns) {
      io_detail::line_error(name, line,
                            "a row of " + std::to_string(count) + " heights; the first row has " +
                                std::to_string(h.columns));
    }
    ++h.rows;
  }
  return h;
}

}  // namespace

Heightmap read_heightmap(const fs::path& path, bool invert) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(ErrorCode::Io, "cannot open " + path.string());
  const std::string bytes =
      io_detail::read_all(in, path.string(), ReadLimits{std::size_t{256} << 20});
  const bool png =
      bytes.size() >= 8 && png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 8) == 0;
  Heightmap h =
      png ? read_png(bytes, path.string(), invert) : read_dat(bytes, path.string(), invert);
  if (h.rows < 2 || h.columns < 2) {
    fail(ErrorCode::Format, path.string() + ": a heightmap needs at least 2 x 2 values, got " +
                                std::to_string(h.columns) + " x " + std::to_string(h.rows));
  }
  return h;
}

Mesh surface_mesh(const Heightmap& h, bool center, Vec3 scale) {
  const std::size_t W = h.columns, H = h.rows;
  double lowest = 0;
  for (double v : h.z) lowest = std::min(lowest, v - 1);  // as OpenSCAD: min(0, min - 1)
  const double dx = center ? -(static_cast<double>(W) - 1) / 2 : 0;
  const double dy = center ? -(static_cast<double>(H) - 1) / 2 : 0;
  Mesh m;
  m.vertices.reserve(2 * W * H);
  for (int layer = 0; layer < 2; ++layer) {
    for (std::size_t r = 0; r < H; ++r) {
      for (std::size_t c = 0; c < W; ++c) {
        const double z = layer == 0 ? h.z[r * W + c] : lowest;
        m.vertices.push_back({scale.x * (static_cast<double>(c) + dx),
                              scale.y * (static_cast<double>(r) + dy), scale.z * z});
      }
    }
  }
  auto top = [&](std::size_t c, std::size_t r) { return static_cast<std::uint32_t>(r * W + c); };
  auto bottom = [&](std::size_t c, std::size_t r) {
    return static_cast<std::uint32_t>(W * H + r * W + c);
  };
  for (std::size_t r = 0; r + 1 < H; ++r) {
    for (std::size_t c = 0; c + 1 < W; ++c) {
      m.triangles.push_back({top(c, r), top(c + 1, r), top(c + 1, r + 1)});
      m.triangles.push_back({top(c, r), top(c + 1, r + 1), top(c, r + 1)});
      m.triangles.push_back({bottom(c, r), bottom(c + 1, r + 1), bottom(c + 1, r)});
      m.triangles.push_back({bottom(c, r), bottom(c, r + 1), bottom(c + 1, r + 1)});
    }
  }
  // The walls, walking the border counter-clockwise seen from above.
  std::vector<std::pair<std::size_t, std::size_t>> ring;
  for (std::size_t c = 0; c + 1 < W; ++c) ring.emplace_back(c, 0);
  for (std::size_t r = 0; r + 1 < H; ++r) ring.emplace_back(W - 1, r);
  for (std::size_t c = W - 1; c > 0; --c) ring.emplace_back(c, H - 1);
  for (std::size_t r = H - 1; r > 0; --r) ring.emplace_back(0, r);
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const auto [ac, ar] = ring[k];
    const auto [bc, br] = ring[(k + 1) % ring.size()];
    m.triangles.push_back({bottom(ac, ar), bottom(bc, br), top(bc, br)});
    m.triangles.push_back({bottom(ac, ar), top(bc, br), top(ac, ar)});
  }
  if (scale.x * scale.y * scale.z < 0) {
    for (Triangle& t : m.triangles) std::swap(t[1], t[2]);
  }
  return m;
}

}  // namespace versor
