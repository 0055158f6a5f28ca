// The rasterizer behind versor/render.h: framing, a depth buffer of face
// indices, Lambert shading resolved once a pixel, outlines from the faces
// of neighbouring pixels.
#include <versor/error.h>
#include <versor/render.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>

namespace versor {

namespace {

constexpr double kDegree = std::numbers::pi / 180;
constexpr std::uint32_t kNoFace = UINT32_MAX;
// Light: ambient plus Lambert from a direction above and left of the camera.
constexpr double kAmbient = 0.3;
constexpr double kDiffuse = 0.7;
// Neighbouring pixels whose faces differ by more than this angle (degrees)
// are outlined: a fold. Facets of a sphere of 16 segments and more differ
// by less.
constexpr double kFoldAngle = 30;
constexpr double kOutlineShade = 0.3;  // an outlined pixel keeps this much of its colour

Vec3 unit(Vec3 v) {
  const double n = norm(v);
  return n > 0 ? v / n : v;
}

std::array<Vec3, 8> corners(const Box& b) {
  std::array<Vec3, 8> c;
  for (int i = 0; i < 8; ++i)
    c[i] = {(i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y, (i & 4) ? b.max.z : b.min.z};
  return c;
}

// One face as drawn: its colour already shaded, its normal toward the
// camera, and the item it belongs to.
struct Face {
  std::array<std::uint8_t, 3> rgb;
  std::uint32_t item;
  Vec3 normal;
};

std::uint8_t channel(double c) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(c, 0.0, 1.0) * 255));
}

// A vertex on the screen: pixel coordinates and a depth key that is linear
// on the screen and smaller nearer (orthographic: the depth; perspective:
// -1/depth).
struct ScreenPoint {
  double x, y, key;
};

struct Raster {
  int width, height;
  std::vector<float> key;           // depth keys, +inf where nothing is drawn
  std::vector<std::uint32_t> face;  // the face drawn at each pixel, or kNoFace

  Raster(int w, int h)
      : width(w),
        height(h),
        key(static_cast<std::size_t>(w) * h, std::numeric_limits<float>::infinity()),
        face(static_cast<std::size_t>(w) * h, kNoFace) {}

  // Pixels whose centers lie inside the triangle (edges shared by two
  // triangles are drawn once: the top-left rule), nearest face kept.
  void fill(ScreenPoint a, ScreenPoint b, ScreenPoint c, std::uint32_t id) {
    double area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    if (!(std::abs(area) > 0)) return;
    if (area < 0) {
      std::swap(b, c);
      area = -area;
    }
    const double xmin = std::min({a.x, b.x, c.x}), xmax = std::max({a.x, b.x, c.x});
    const double ymin = std::min({a.y, b.y, c.y}), ymax = std::max({a.y, b.y, c.y});
    const int x0 = std::max(0, static_cast<int>(std::floor(xmin - 0.5)));
    const int x1 = std::min(width - 1, static_cast<int>(std::ceil(xmax - 0.5)));
    const int y0 = std::max(0, static_cast<int>(std::floor(ymin - 0.5)));
    const int y1 = std::min(height - 1, static_cast<int>(std::ceil(ymax - 0.5)));
    if (x0 > x1 || y0 > y1) return;
    // Edge p->q: w(x, y) = (q.x - p.x)(y - p.y) - (q.y - p.y)(x - p.x), positive inside
    // (the triangle winds counter-clockwise in these y-down coordinates after the swap).
    struct Edge {
      double a, b, c;  // w = a x + b y + c
      bool top_left;
    };
    auto edge = [](ScreenPoint p, ScreenPoint q) {
      Edge e{-(q.y - p.y), q.x - p.x, 0, false};
      e.c = -(e.a * p.x + e.b * p.y);
      // Inside lies where w > 0; a pixel center exactly on the edge counts
      // for the triangle on one side only.
      e.top_left = (q.y == p.y && q.x < p.x) || q.y > p.y;
      return e;
    };
    const Edge e0 = edge(b, c), e1 = edge(c, a), e2 = edge(a, b);
    for (int y = y0; y <= y1; ++y) {
      const double py = y + 0.5;
      for (int x = x0; x <= x1; ++x) {
        const double px = x + 0.5;
        const double w0 = e0.a * px + e0.b * py + e0.c;
        const double w1 = e1.a * px + e1.b * py + e1.c;
        const double w2 = e2.a * px + e2.b * py + e2.c;
        const bool in0 = w0 > 0 || (w0 == 0 && e0.top_left);
        const bool in1 = w1 > 0 || (w1 == 0 && e1.top_left);
        const bool in2 = w2 > 0 || (w2 == 0 && e2.top_left);
        if (!(in0 && in1 && in2)) continue;
        const float k = static_cast<float>((w0 * a.key + w1 * b.key + w2 * c.key) / area);
        const std::size_t i = static_cast<std::size_t>(y) * width + x;
        if (k < key[i]) {
          key[i] = k;
          face[i] = id;
        }
      }
    }
  }
};

}  // namespace

std::optional<View> parse_view(std::string_view name) {
  static constexpr std::pair<std::string_view, View> kViews[] = {
      {"iso", View::Iso},     {"front", View::Front}, {"back", View::Back},    {"left", View::Left},
      {"right", View::Right}, {"top", View::Top},     {"bottom", View::Bottom}};
  for (const auto& [text, view] : kViews)
    if (text == name) return view;
  return std::nullopt;
}

Camera camera_for(View view) {
  switch (view) {
    case View::Iso:
      return Camera{};
    case View::Front:
      return {0, 0};
    case View::Back:
      return {180, 0};
    case View::Left:
      return {-90, 0};
    case View::Right:
      return {90, 0};
    case View::Top:
      return {0, 90};
    case View::Bottom:
      return {0, -90};
  }
  return Camera{};
}

void check_render_options(const RenderOptions& o) {
  if (o.width < 1 || o.height < 1 || o.width > kMaxRenderSide || o.height > kMaxRenderSide ||
      static_cast<long long>(o.width) * o.height > kMaxRenderPixels) {
    fail(ErrorCode::InvalidArgument,
         "picture size " + std::to_string(o.width) + "x" + std::to_string(o.height) +
             " is out of range (each side 1 to " + std::to_string(kMaxRenderSide) + ", at most " +
             std::to_string(kMaxRenderPixels) + " pixels)");
  }
  const Camera& c = o.camera;
  if (!std::isfinite(c.azimuth) || !std::isfinite(c.elevation) || !std::isfinite(c.distance) ||
      c.distance < 0 || c.elevation < -90 || c.elevation > 90) {
    fail(ErrorCode::InvalidArgument,
         "camera " + format_number(c.azimuth) + "," + format_number(c.elevation) + "," +
             format_number(c.distance) +
             " is out of range (elevation -90 to 90 degrees, distance 0 or more)");
  }
}

Vec3 Projection::project(Vec3 p) const {
  if (ortho) {
    const Vec3 d = p - center;
    return {width / 2.0 + scale * (dot(d, right) - u0), height / 2.0 - scale * (dot(d, up) - v0),
            -dot(d, toward)};
  }
  const Vec3 q = p - eye;
  const double depth = -dot(q, toward);
  return {width / 2.0 + focal * dot(q, right) / depth, height / 2.0 - focal * dot(q, up) / depth,
          depth};
}

Projection frame(const Box& box, const RenderOptions& o) {
  Projection pr;
  pr.width = o.width;
  pr.height = o.height;
  pr.ortho = o.ortho;
  const double az = o.camera.azimuth * kDegree, el = o.camera.elevation * kDegree;
  pr.toward = {std::cos(el) * std::sin(az), -std::cos(el) * std::cos(az), std::sin(el)};
  pr.right = {std::cos(az), std::sin(az), 0};
  pr.up = unit(cross(pr.toward, pr.right));
  pr.center = 0.5 * (box.min + box.max);
  const std::array<Vec3, 8> cs = corners(box);
  const double diagonal = norm(box.max - box.min);
  const double size = diagonal > 0 ? diagonal : 1;  // a single point: a unit scene
  if (o.ortho) {
    double umin = INFINITY, umax = -INFINITY, vmin = INFINITY, vmax = -INFINITY;
    for (const Vec3& c : cs) {
      const double u = dot(c - pr.center, pr.right), v = dot(c - pr.center, pr.up);
      umin = std::min(umin, u), umax = std::max(umax, u);
      vmin = std::min(vmin, v), vmax = std::max(vmax, v);
    }
    // An extent that is (nearly) nothing, as a flat shape seen edge on, does
    // not limit the scale.
    const double du = umax - umin > 1e-9 * size ? umax - umin : 0;
    const double dv = vmax - vmin > 1e-9 * size ? vmax - vmin : 0;
    const double sx = du > 0 ? o.width / du : INFINITY, sy = dv > 0 ? o.height / dv : INFINITY;
    const double s = std::min(sx, sy);
    pr.scale = kFill * (std::isfinite(s) ? s : std::min(o.width, o.height) / size);
    pr.u0 = (umin + umax) / 2;
    pr.v0 = (vmin + vmax) / 2;
    return pr;
  }
  pr.focal = std::min(o.width, o.height) / 2.0 / std::tan(kFieldOfView / 2 * kDegree);
  double distance = o.camera.distance;
  if (distance == 0) {
    // The nearest eye from which every corner of the box lies within kFill
    // of the picture: a corner at (u, v) on the screen axes and w toward the
    // camera needs focal·|u| / (d - w) <= kFill·width/2, and so for v.
    for (const Vec3& c : cs) {
      const Vec3 d = c - pr.center;
      const double u = std::abs(dot(d, pr.right)), v = std::abs(dot(d, pr.up));
      const double w = dot(d, pr.toward);
      distance = std::max({distance, w + pr.focal * u / (kFill * o.width / 2),
                           w + pr.focal * v / (kFill * o.height / 2), w + 0.01 * size});
    }
  }
  pr.eye = pr.center + distance * pr.toward;
  return pr;
}

Image render(const std::vector<RenderItem>& items, const RenderOptions& o) {
  check_render_options(o);
  Box box;
  std::size_t triangles = 0;
  for (const RenderItem& item : items) {
    if (!item.mesh || item.mesh->triangles.empty()) continue;
    triangles += item.mesh->triangles.size();
    for (const Triangle& t : item.mesh->triangles)
      for (std::uint32_t v : t) box.add(item.mesh->vertices.at(v));
  }
  if (triangles == 0) fail(ErrorCode::InvalidArgument, "nothing to draw: the shapes are empty");
  const Projection pr = frame(box, o);
  const double size = std::max(norm(box.max - box.min), 1e-12);
  // Light from above and left of the camera (see the file's comment).
  const Vec3 light = unit(1.5 * pr.toward + 0.8 * pr.up - 0.4 * pr.right);
  // Perspective: geometry nearer than this to the eye is cut away.
  const double near = 1e-3 * size;

  Raster raster(o.width, o.height);
  std::vector<Face> faces;
  faces.reserve(triangles);
  std::vector<ScreenPoint> screen;
  std::vector<double> depth;
  for (std::uint32_t item = 0; item < items.size(); ++item) {
    if (!items[item].mesh) continue;
    const Mesh& m = *items[item].mesh;
    const Color& c = items[item].color;
    screen.resize(m.vertices.size());
    depth.resize(m.vertices.size());
    for (std::size_t i = 0; i < m.vertices.size(); ++i) {
      const Vec3 p = pr.project(m.vertices[i]);
      depth[i] = p.z;
      screen[i] = {p.x, p.y, pr.ortho ? p.z : -1 / p.z};
    }
    for (const Triangle& t : m.triangles) {
      const Vec3 a = m.vertices[t[0]], b = m.vertices[t[1]], d = m.vertices[t[2]];
      Vec3 n = cross(b - a, d - a);
      const double len = norm(n);
      if (!(len > 0)) continue;
      n = n / len;
      // Lit as seen: a face shown from its back turns its normal round.
      const Vec3 to_camera = pr.ortho ? pr.toward : pr.eye - a;
      if (dot(n, to_camera) < 0) n = -n;
      const double shade = kAmbient + kDiffuse * std::max(0.0, dot(n, light));
      const auto id = static_cast<std::uint32_t>(faces.size());
      faces.push_back(
          {{channel(c.r * shade), channel(c.g * shade), channel(c.b * shade)}, item, n});
      if (pr.ortho || (depth[t[0]] >= near && depth[t[1]] >= near && depth[t[2]] >= near)) {
        raster.fill(screen[t[0]], screen[t[1]], screen[t[2]], id);
        continue;
      }
      // Perspective, the triangle reaches behind the near plane: keep the
      // part in front (Sutherland-Hodgman against depth >= near).
      std::array<Vec3, 3> in{a, b, d};
      std::array<double, 3> din{depth[t[0]], depth[t[1]], depth[t[2]]};
      std::vector<Vec3> kept;
      for (int k = 0; k < 3; ++k) {
        const int j = (k + 1) % 3;
        if (din[k] >= near) kept.push_back(in[k]);
        if ((din[k] >= near) != (din[j] >= near)) {
          const double s = (near - din[k]) / (din[j] - din[k]);
          kept.push_back(in[k] + s * (in[j] - in[k]));
        }
      }
      auto point = [&](Vec3 p) {
        const Vec3 q = pr.project(p);
        return ScreenPoint{q.x, q.y, -1 / std::max(q.z, near)};
      };
      for (std::size_t k = 2; k < kept.size(); ++k)
        raster.fill(point(kept[0]), point(kept[k - 1]), point(kept[k]), id);
    }
  }

  Image image;
  image.width = o.width;
  image.height = o.height;
  image.has_alpha = o.background.a < 1;
  image.rgba.resize(static_cast<std::size_t>(o.width) * o.height * 4);
  const std::array<std::uint8_t, 4> background{channel(o.background.r), channel(o.background.g),
                                               channel(o.background.b), channel(o.background.a)};
  const double fold = std::cos(kFoldAngle * kDegree);
  // Depth steps larger than this between neighbours are silhouettes of one
  // item against itself: a few pixels' worth of model units, and a little
  // of the model's size.
  auto linear_depth = [&](std::size_t i) {
    return pr.ortho ? static_cast<double>(raster.key[i]) : -1 / static_cast<double>(raster.key[i]);
  };
  auto outlined = [&](std::size_t i, std::size_t j) {
    const std::uint32_t f = raster.face[i], g = raster.face[j];
    if (f == kNoFace) return false;  // lines go on the model, not the background
    if (g == kNoFace) return true;
    const Face& a = faces[f];
    const Face& b = faces[g];
    if (a.item != b.item) return raster.key[i] < raster.key[j];
    if (dot(a.normal, b.normal) < fold) return raster.key[i] <= raster.key[j];
    const double di = linear_depth(i), dj = linear_depth(j);
    const double pixel = pr.ortho ? 1 / pr.scale : di / pr.focal;  // model units a pixel
    return dj - di > 0.02 * size + 4 * pixel;
  };
  for (int y = 0; y < o.height; ++y) {
    for (int x = 0; x < o.width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * o.width + x;
      std::uint8_t* px = &image.rgba[4 * i];
      const std::uint32_t f = raster.face[i];
      if (f == kNoFace) {
        std::copy(background.begin(), background.end(), px);
        continue;
      }
      double k = 1;
      if (o.outline) {
        const bool edge =
            (x + 1 < o.width && outlined(i, i + 1)) || (x > 0 && outlined(i, i - 1)) ||
            (y + 1 < o.height && outlined(i, i + o.width)) || (y > 0 && outlined(i, i - o.width));
        if (edge) k = kOutlineShade;
      }
      const Face& face = faces[f];
      for (int ch = 0; ch < 3; ++ch)
        px[ch] = static_cast<std::uint8_t>(std::lround(face.rgb[ch] * k));
      px[3] = 255;
    }
  }
  return image;
}

}  // namespace versor
