// Exact solids on CGAL Surface_mesh with Epeck, and their corefinement
// booleans. The only translation unit of csg/ with the corefinement headers.
#include <versor/budget.h>
#include <versor/csg.h>
#include <versor/error.h>
#include <versor/timings.h>

#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>

#include <algorithm>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <tuple>
#include <utility>

#include "csg/exact_mesh.h"
#include "csg/plane_mesh.h"
#include "geometry/surface_mesh.h"

namespace versor {
namespace {

using cgal::EK;
using cgal::ExactMesh;
namespace PMP = CGAL::Polygon_mesh_processing;

Vec3 rounded(const EK::Point_3& p) {
  return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
}

Box box_of(const ExactMesh& m) {
  Box b;
  for (const auto v : m.vertices()) b.add(rounded(m.point(v)));
  return b;
}

// Replaces each point's lazy construction history by its exact value, so
// chained operations do not grow the lazy DAG without bound.
void make_exact(ExactMesh& m) {
  for (const auto v : m.vertices()) CGAL::exact(m.point(v));
}

// Which plane patch of an operand each face of a corefinement result was
// cut from (cgal::Origins): the second operand's ids follow the first's.
struct FaceOrigins {
  FaceOrigins(const ExactMesh& first, const cgal::Planes& pa, const cgal::Planes& pb)
      : a(&first), in_a(pa), in_b(pb) {
    std::uint32_t split = 0;
    for (const std::uint32_t id : in_a) split = std::max(split, id + 1);
    for (std::uint32_t& id : in_b) id += split;
    out.split = split;
  }
  cgal::Planes& of(const ExactMesh& tm) { return &tm == a ? in_a : in_b; }
  static std::uint32_t get(const cgal::Planes& v, std::size_t f) {
    return f < v.size() ? v[f] : kUnknown;
  }
  static void set(cgal::Planes& v, std::size_t f, std::uint32_t id) {
    if (v.size() <= f) v.resize(f + 1, kUnknown);
    v[f] = id;
  }
  static constexpr std::uint32_t kUnknown = std::numeric_limits<std::uint32_t>::max();
  const ExactMesh* a;
  cgal::Planes in_a, in_b;
  cgal::Origins out;
  std::uint32_t current = kUnknown;
};

// Corefinement calls back as it splits faces and copies them to the output.
struct OriginVisitor : PMP::Corefinement::Default_visitor<ExactMesh> {
  using Face = ExactMesh::Face_index;
  FaceOrigins* o;
  const Budget* budget;
  OriginVisitor(FaceOrigins* origins, const Budget* b) : o(origins), budget(b) {}
  void before_subface_creations(Face f, ExactMesh& tm) {
    // Splitting faces is the long part of one corefinement: a time limit
    // stops it here, not only between operations.
    step();
    o->current = o->get(o->of(tm), f);
  }
  // The phase before it reports its steps too: finding the pairs of boxes
  // that meet, intersecting edges with faces and coplanar faces. (CGAL calls
  // these through a reference to this visitor; they hide the base's.)
  void progress_filtering_intersections(double) { step(); }
  void edge_face_intersections_step() { step(); }
  void intersection_of_coplanar_faces_step() { step(); }
  void step() {
    if ((++calls & 255) == 0) budget->check();
  }
  std::uint32_t calls = 0;
  void after_subface_created(Face f, ExactMesh& tm) { o->set(o->of(tm), f, o->current); }
  void after_face_copy(Face from, const ExactMesh& tm, Face to, ExactMesh&) {
    o->set(o->out.origin, to, o->get(o->of(tm), from));
  }
};

// Appends `src` to `dst` as a separate component.
void append(ExactMesh& dst, const ExactMesh& src) {
  std::vector<ExactMesh::Vertex_index> map(src.number_of_vertices() +
                                           src.number_of_removed_vertices());
  for (const auto v : src.vertices()) map[v] = dst.add_vertex(src.point(v));
  for (const auto f : src.faces()) {
    std::array<ExactMesh::Vertex_index, 3> t;
    int i = 0;
    for (const auto v : CGAL::vertices_around_face(src.halfedge(f), src)) t[i++] = map[v];
    dst.add_face(t[0], t[1], t[2]);
  }
}

// Whether the halfedge structure is consistent and every face a triangle,
// by bounded steps (a corrupt `next` cycle would make a face circulator run
// forever). CGAL's corefinement can leave a corrupt one where its result
// would be pinched at a vertex.
bool well_formed(const ExactMesh& m) {
  for (const auto h : m.halfedges()) {
    if (m.opposite(m.opposite(h)) != h || m.prev(m.next(h)) != h || m.next(m.prev(h)) != h ||
        m.target(h) != m.source(m.next(h))) {
      return false;
    }
  }
  for (const auto f : m.faces()) {
    const auto h = m.halfedge(f);
    if (m.next(m.next(m.next(h))) != h || m.face(m.next(h)) != f || m.face(m.prev(h)) != f)
      return false;
  }
  return true;
}

// A point where parts of the mesh meet at a point only: a vertex whose
// faces form more than one fan (corefinement leaves such a corner as one
// vertex that the halfedge structure cannot circle, and a later
// corefinement can then crash or loop), or two vertices at one point.
std::optional<Vec3> cgal_pinch(const ExactMesh& m) {
  std::vector<std::uint32_t> faces(m.number_of_vertices() + m.number_of_removed_vertices(), 0);
  for (const auto f : m.faces())
    for (const auto v : CGAL::vertices_around_face(m.halfedge(f), m)) ++faces[v];
  for (const auto v : m.vertices()) {
    std::uint32_t fan = 0;
    for (const auto h : CGAL::halfedges_around_target(m.halfedge(v), m)) fan += !m.is_border(h);
    if (fan != faces[v]) return rounded(m.point(v));
  }
  std::vector<std::pair<Vec3, ExactMesh::Vertex_index>> at;
  at.reserve(m.number_of_vertices());
  for (const auto v : m.vertices()) {
    at.push_back({rounded(m.point(v)), v});
  }
  std::sort(at.begin(), at.end(), [](const auto& l, const auto& r) {
    return std::tie(l.first.x, l.first.y, l.first.z) < std::tie(r.first.x, r.first.y, r.first.z);
  });
  for (std::size_t i = 0; i < at.size(); ++i)
    for (std::size_t j = i + 1; j < at.size() && at[j].first == at[i].first; ++j)
      if (m.point(at[i].second) == m.point(at[j].second)) return at[i].first;
  return std::nullopt;
}

}  // namespace

// A Solid is held in one of three forms, whichever made it: a checked
// double mesh (from_mesh: a leaf, snapped by the plane engine when it is
// used), the plane engine's exact result, or CGAL's exact mesh. The CGAL
// form of the first two is made when a CGAL operation first needs it (the
// plane engine's rounded to doubles: only a fallback mixes the engines).
struct Solid::Impl {
  Box box;
  std::shared_ptr<const Mesh> leaf;
  std::shared_ptr<const plane::PlaneMesh> plane;

  const ExactMesh& mesh() const {
    std::call_once(once_, [this] {
      if (has_cgal_) return;
      const Mesh m = leaf ? *leaf : plane ? plane::to_mesh(*plane) : Mesh{};
      if (!cgal::to_surface_mesh(m, cgal_))
        fail(ErrorCode::Geometry, "an operand is not a 2-manifold");
      planes_ = cgal::plane_patches(cgal_);
    });
    return cgal_;
  }
  const cgal::Planes& planes() const {
    mesh();
    return planes_;
  }
  void set_cgal(ExactMesh m, cgal::Planes p) {
    cgal_ = std::move(m);
    planes_ = std::move(p);
    has_cgal_ = true;
  }
  bool has_cgal() const { return has_cgal_; }

 private:
  mutable std::once_flag once_;
  mutable ExactMesh cgal_;
  mutable cgal::Planes planes_;  // the plane patch of each face
  bool has_cgal_ = false;
};

namespace {

Solid make(ExactMesh mesh, cgal::Planes planes) {
  auto impl = std::make_shared<Solid::Impl>();
  impl->box = box_of(mesh);
  impl->set_cgal(std::move(mesh), std::move(planes));
  return Solid(std::move(impl));
}

}  // namespace

Solid::Solid() : impl_(std::make_shared<const Impl>()) {}

Solid Solid::from_mesh(const Mesh& m) {
  if (m.triangles.empty()) return {};
  validate_solid(m, "an operand");
  auto impl = std::make_shared<Impl>();
  impl->box = versor::bounds(m);
  impl->leaf = std::make_shared<const Mesh>(m);
  return Solid(std::move(impl));
}

namespace plane {

Solid solid_of(std::shared_ptr<const PlaneMesh> m) {
  if (m->empty()) return {};
  auto impl = std::make_shared<Solid::Impl>();
  impl->box = m->box;
  impl->plane = std::move(m);
  return Solid(std::move(impl));
}

Operand operand_of(const Solid& s) {
  const Solid::Impl& i = s.impl();
  if (i.plane) return {nullptr, i.plane.get(), nullptr};
  if (i.leaf) return {i.leaf.get(), nullptr, nullptr};
  return {nullptr, nullptr, &s};
}

}  // namespace plane

bool Solid::empty() const {
  if (impl_->plane) return impl_->plane->empty();
  if (impl_->leaf) return impl_->leaf->triangles.empty();
  return !impl_->has_cgal() || impl_->mesh().number_of_faces() == 0;
}
std::size_t Solid::triangles() const {
  if (impl_->plane) return plane::triangle_count(*impl_->plane);
  if (impl_->leaf) return impl_->leaf->triangles.size();
  return impl_->has_cgal() ? impl_->mesh().number_of_faces() : 0;
}
Box Solid::bounds() const {
  return impl_->box;
}
std::optional<Vec3> Solid::pinch() const {
  if (empty()) return std::nullopt;
  return cgal_pinch(impl_->mesh());
}

const std::vector<std::uint32_t>& Solid::face_patches() const {
  return impl_->planes();
}

Mesh Solid::to_mesh(const Budget& budget) const {
  if (!impl_->plane) return to_mesh();
  const StageTimer timer(Stage::Mesh);
  return plane::to_mesh(*impl_->plane, nullptr, &budget);
}

Mesh Solid::to_mesh() const {
  const StageTimer timer(Stage::Mesh);
  if (impl_->plane) return plane::to_mesh(*impl_->plane);
  if (impl_->leaf) return *impl_->leaf;
  if (!impl_->has_cgal()) return {};
  return cgal::from_surface_mesh(impl_->mesh(), [](const EK::FT& x) { return CGAL::to_double(x); });
}

Solid Solid::transformed(const Mat4& m) const {
  if (empty()) return *this;
  // Row i of the map applied to p, with the zero entries (most of them for
  // a translation or a quarter turn) and unit factors left out of the
  // exact arithmetic.
  auto row = [&](const EK::Point_3& p, int i) {
    std::optional<EK::FT> sum;
    auto add = [&](const EK::FT& term) { sum = sum ? *sum + term : term; };
    for (int j = 0; j < 3; ++j) {
      const double c = m.m[i][j];
      if (c == 1)
        add(p.cartesian(j));
      else if (c != 0)
        add(c * p.cartesian(j));
    }
    if (m.m[i][3] != 0) add(EK::FT(m.m[i][3]));
    return sum ? *sum : EK::FT(0);
  };
  ExactMesh e = impl_->mesh();
  for (const auto v : e.vertices()) {
    const EK::Point_3 p = e.point(v);
    e.point(v) = EK::Point_3(row(p, 0), row(p, 1), row(p, 2));
  }
  if (m.determinant3() < 0) PMP::reverse_face_orientations(e);
  make_exact(e);
  return make(std::move(e), impl_->planes());  // an affine map keeps planes planes
}

Solid Solid::disjoint_union(const std::vector<Solid>& parts) {
  ExactMesh e;
  cgal::Planes planes;
  std::uint32_t next = 0;
  for (const Solid& s : parts) {
    if (s.empty()) continue;
    append(e, s.impl_->mesh());
    std::uint32_t count = 0;
    for (const std::uint32_t id : s.impl_->planes()) {
      planes.push_back(next + id);
      count = std::max(count, id + 1);
    }
    next += count;
  }
  return make(std::move(e), std::move(planes));
}

namespace {

std::optional<Solid> corefine(const Solid& a, const Solid& b, BoolOp op, bool pinched_ok,
                              const Budget& budget) {
  const StageTimer timer(Stage::Boolean);
  if (a.empty() || b.empty()) {
    switch (op) {
      case BoolOp::Union:
        return a.empty() ? b : a;
      case BoolOp::Difference:
        return a;
      case BoolOp::Intersection:
        return Solid();
    }
  }
  // A corner where two parts of an operand meet is outside what
  // corefinement handles (it can crash on one): refused, with the place.
  for (const Solid* s : {&a, &b}) {
    if (const std::optional<Vec3> at = cgal_pinch(s->impl().mesh())) {
      fail(ErrorCode::Geometry,
           std::string("an operand of the ") + name_of(op) + " has two parts meeting at " +
               to_string(*at) +
               " only, which cannot be combined further; move them apart or overlap them");
    }
  }
  // Corefinement refines its inputs in place: work on copies, Solids are values.
  ExactMesh x = a.impl().mesh(), y = b.impl().mesh(), out;
  bool ok = false;
  FaceOrigins origins(x, a.impl().planes(), b.impl().planes());
  const auto np = CGAL::parameters::visitor(OriginVisitor{&origins, &budget});
  switch (op) {
    case BoolOp::Union:
      ok = PMP::corefine_and_compute_union(x, y, out, np);
      break;
    case BoolOp::Difference:
      ok = PMP::corefine_and_compute_difference(x, y, out, np);
      break;
    case BoolOp::Intersection:
      ok = PMP::corefine_and_compute_intersection(x, y, out, np);
      break;
  }
  if (!ok || !well_formed(out)) return std::nullopt;
  if (!pinched_ok && cgal_pinch(out)) return std::nullopt;
  make_exact(out);
  cgal::Planes planes = cgal::merge_coplanar_patches(out, origins.out);
  return make(std::move(out), std::move(planes));
}

}  // namespace

Solid boolean(const Solid& a, const Solid& b, BoolOp op, const Budget& budget) {
  if (std::optional<Solid> r = corefine(a, b, op, true, budget)) return *std::move(r);
  fail(ErrorCode::Geometry, std::string("the ") + name_of(op) +
                                " has no valid result: it would not be a closed 2-manifold "
                                "(operands that touch only along an edge or at a point, or "
                                "an operand that intersects itself)");
}

std::optional<Solid> try_boolean(const Solid& a, const Solid& b, BoolOp op, const Budget& budget) {
  return corefine(a, b, op, false, budget);
}

}  // namespace versor
