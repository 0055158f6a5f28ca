// Evaluation (versor/eval.h): a shape's node under its record, and where a
// primitive enters an exact boolean.
#include <versor/error.h>
#include <versor/eval.h>

#include <algorithm>
#include <cstdint>

#include "csg/plane_mesh.h"
#include "geometry/validate.h"
#include "model/node.h"
#include "model/site.h"

namespace versor {
Mesh to_mesh(const Shape& s, const Budget& budget) {
  if (s.dim() != Dim::Three)
    fail(ErrorCode::InvalidArgument, s.kind() + " is 2D; extrude it to get a solid");
  return transformed(at_site(s, [&] { return s.node().mesh(budget); }), s.transform().matrix());
}

namespace {

// Whether every patch of `exact` covering more than 1/16 of the surface lies
// in one patch of `rounded` (both per face of `m`, in its triangle order).
bool keeps_large_faces_flat(const Mesh& m, const std::vector<std::uint32_t>& exact,
                            const std::vector<std::uint32_t>& rounded) {
  if (exact.size() != m.triangles.size() || rounded.size() != exact.size()) return false;
  std::uint32_t count = 0;
  for (const std::uint32_t id : exact) count = std::max(count, id + 1);
  std::vector<double> patch_area(count, 0);
  constexpr std::uint32_t kNone = UINT32_MAX;
  std::vector<std::uint32_t> image(count, kNone);
  std::vector<char> bent(count, 0);
  double total = 0;
  for (std::size_t f = 0; f < exact.size(); ++f) {
    const Triangle& t = m.triangles[f];
    const double a =
        norm(cross(m.vertices[t[1]] - m.vertices[t[0]], m.vertices[t[2]] - m.vertices[t[0]])) / 2;
    total += a;
    patch_area[exact[f]] += a;
    std::uint32_t& to = image[exact[f]];
    if (to == kNone) to = rounded[f];
    if (to != rounded[f]) bent[exact[f]] = 1;
  }
  for (std::uint32_t p = 0; p < count; ++p)
    if (bent[p] && patch_area[p] > total / 16) return false;
  return true;
}

}  // namespace

Solid to_solid(const Shape& s, const Budget& budget) {
  if (s.dim() != Dim::Three)
    fail(ErrorCode::InvalidArgument, s.kind() + " is 2D; extrude it to get a solid");
  const Solid own = at_site(s, [&] { return s.node().solid(budget); });
  if (s.transform().is_identity()) return own;
  const Mat4 m = s.transform().matrix();
  const auto* leaf = dynamic_cast<const MeshNode*>(&s.node());
  if (leaf && m.axis_aligned()) {
    // A primitive moved, scaled or turned by quarter turns is placed at the
    // nearest doubles, as it would be exported on its own, unless that bends
    // one of its large flat faces or makes it self-intersect (or a face
    // degenerate). Booleans on 53-bit coordinates cost about half as much as
    // on the longer exact images (bench/run plate_holes, sphere_grid).
    // Other maps keep the exact image: a turned box's faces stay flat, and
    // slivers between slightly turned solids keep the shapes the float
    // rounding at export is known to repair.
    try {
      Mesh placed = transformed(leaf->mesh(budget), m);
      Solid rounded = Solid::from_mesh(placed);
      if (keeps_large_faces_flat(placed, own.face_patches(), rounded.face_patches()) &&
          find_self_intersections(placed, budget).pairs == 0)
        return rounded;
    } catch (const Error& e) {
      if (e.code() == ErrorCode::Limit) throw;
      // rounding broke it: the exact image below
    }
  }
  // The record of a boolean result is applied exactly, so nested booleans
  // never round in between.
  return own.transformed(m);
}

double volume_of(const Shape& s, const Budget& budget) {
  if (s.dim() == Dim::Three &&
      (dynamic_cast<const BooleanNode*>(&s.node()) || dynamic_cast<const MatrixNode*>(&s.node()))) {
    const Solid own = at_site(s, [&] { return s.node().solid(budget); });
    if (const plane::PlaneMesh* pm = plane::operand_of(own).solid)
      return pm->volume * s.transform().matrix().determinant3();
  }
  return volume(to_mesh(s, budget));
}

Polygon2 to_polygon(const Shape& s, const Budget& budget) {
  if (s.dim() != Dim::Two) fail(ErrorCode::InvalidArgument, s.kind() + " is 3D, not 2D");
  return transformed(at_site(s, [&] { return s.node().polygon(budget); }), s.transform().matrix());
}

}  // namespace versor
