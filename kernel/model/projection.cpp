// Shape::projection: a solid's shadow on z = 0, or its section there.
#include <versor/clip.h>
#include <versor/error.h>
#include <versor/eval.h>
#include <versor/shape.h>

#include <unordered_map>

#include "model/node.h"

namespace versor {
namespace {

// The shadow: the union of the projections of the faces that look up (over
// a closed solid every vertical line through the shadow meets one first).
Polygon2 shadow(const Mesh& m) {
  std::vector<Polygon2> faces;
  for (const Triangle& t : m.triangles) {
    const Vec3 a = m.vertices[t[0]], b = m.vertices[t[1]], c = m.vertices[t[2]];
    const double up = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    if (!(up > 0)) continue;  // facing down or seen edge-on
    faces.push_back({{{{a.x, a.y}, {b.x, b.y}, {c.x, c.y}}}});
  }
  return boolean2d(faces, BoolOp::Union);
}

// The section at z = 0: each face crossing the plane gives a segment, turned
// so that the solid lies to its left; segments meet at the points where
// edges cross, named by the edge, and chain into rings. A vertex on the
// plane counts as below it (the plane is taken a hair above z = 0), so every
// crossing lies inside an edge from below to above or at its lower end, the
// rings stay closed wherever the plane meets vertices, edges or faces, and a
// solid standing on z = 0 is cut at its foot.
Polygon2 section(const Mesh& m) {
  auto above = [&](std::uint32_t i) { return m.vertices[i].z > 0; };
  auto key = [](std::uint32_t a, std::uint32_t b) {
    if (a > b) std::swap(a, b);
    return (std::uint64_t{a} << 32) | b;
  };
  auto crossing = [&](std::uint32_t a, std::uint32_t b) {
    if (a > b) std::swap(a, b);  // the same point from both faces
    const Vec3 p = m.vertices[a], q = m.vertices[b];
    if (q.z == 0) return Vec2{q.x, q.y};
    if (p.z == 0) return Vec2{p.x, p.y};
    const double t = p.z / (p.z - q.z);
    return Vec2{p.x + (q.x - p.x) * t, p.y + (q.y - p.y) * t};
  };
  std::unordered_map<std::uint64_t, std::uint64_t> next;  // segment from edge -> to edge
  std::unordered_map<std::uint64_t, Vec2> point;
  for (const Triangle& t : m.triangles) {
    // Walking the (counter-clockwise) triangle's edges in order, the segment
    // goes from the edge where the boundary goes down to the one where it
    // comes up again: then the solid, behind the outward face, lies to its
    // left seen from above.
    std::uint64_t from = 0, to = 0;
    int found = 0;
    for (int i = 0; i < 3; ++i) {
      const std::uint32_t a = t[i], b = t[(i + 1) % 3];
      if (above(a) == above(b)) continue;
      point.emplace(key(a, b), crossing(a, b));
      if (above(a)) {
        from = key(a, b);  // going down: the segment starts here
      } else {
        to = key(a, b);
      }
      ++found;
    }
    if (found == 2) next[from] = to;
  }
  Polygon2 p;
  while (!next.empty()) {
    auto& ring = p.rings.emplace_back();
    std::uint64_t at = next.begin()->first;
    while (true) {
      auto it = next.find(at);
      if (it == next.end()) break;
      ring.push_back(point.at(at));
      at = it->second;
      next.erase(it);
    }
  }
  return boolean2d({p}, BoolOp::Union);
}

}  // namespace

Shape Shape::projection(bool cut, const Budget& budget) const {
  if (dim() != Dim::Three)
    fail(ErrorCode::InvalidArgument, "projection needs a 3D shape, got " + kind());
  const Mesh m = to_mesh(*this, budget);
  return {std::make_shared<PolygonNode>(
              std::string(cut ? "section at z = 0" : "projection") + " of (" + describe() + ")",
              cut ? section(m) : shadow(m)),
          {}};
}

}  // namespace versor
