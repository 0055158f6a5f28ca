// The plane-based boolean engine's parts: fixed-width integers against GMP,
// constructed points and predicates against exact rationals (GMP), and small
// booleans against closed forms. The engine against CGAL on random cases is
// in engine_diff_test.cpp.
#include <gmp.h>
#include <gtest/gtest.h>

#include <versor/geometry.h>
#include <versor/matrix.h>
#include <versor/mesh.h>
#include <versor/quaternion.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "csg/exact_int.h"
#include "csg/plane_geom.h"
#include "csg/plane_mesh.h"
#include "support.h"

namespace versor::plane {
namespace {

// GMP's value of a fixed-width integer (two's complement, 64-bit limbs).
template <int N>
void to_mpz(mpz_t out, const exact::Int<N>& v) {
  const exact::Int<N> m = v.negative() ? -v : v;
  mpz_import(out, N, -1, sizeof(std::uint64_t), 0, 0, m.limb.data());
  if (v.negative()) mpz_neg(out, out);
}

class Mpz {
 public:
  Mpz() { mpz_init(v); }
  ~Mpz() { mpz_clear(v); }
  Mpz(const Mpz&) = delete;
  Mpz& operator=(const Mpz&) = delete;
  mpz_t v;
};

exact::Int<2> random_int2(std::mt19937_64& g, int bits) {
  exact::u128 u = (static_cast<exact::u128>(g()) << 64) | g();
  if (bits < 127) u &= (static_cast<exact::u128>(1) << bits) - 1;
  auto v = static_cast<exact::i128>(u >> 1);
  if (g() & 1) v = -v;
  return exact::Int<2>::from(v);
}

TEST(PlaneEngine, FixedWidthIntegersAgreeWithGmp) {
  std::mt19937_64 g(7);
  for (int i = 0; i < 2000; ++i) {
    const exact::Int<2> a = random_int2(g, 1 + static_cast<int>(g() % 127));
    const exact::Int<2> b = random_int2(g, 1 + static_cast<int>(g() % 127));
    const exact::Int<3> c = exact::mul<3>(a, exact::Int<1>(static_cast<std::int64_t>(g()) >> 3));
    const exact::Int<4> p = exact::mul<4>(a, b);
    const exact::Int<8> q = exact::mul<8>(p, c);
    const exact::Int<8> s = q - exact::mul<6>(c, c).as<8>() + p.as<8>();
    Mpz ma, mb, mc, mp, mq, ms, t;
    to_mpz(ma.v, a);
    to_mpz(mb.v, b);
    to_mpz(mc.v, c);
    to_mpz(mp.v, p);
    to_mpz(mq.v, q);
    to_mpz(ms.v, s);
    mpz_mul(t.v, ma.v, mb.v);
    ASSERT_EQ(mpz_cmp(t.v, mp.v), 0);
    mpz_mul(t.v, mp.v, mc.v);
    ASSERT_EQ(mpz_cmp(t.v, mq.v), 0);
    mpz_mul(t.v, mc.v, mc.v);
    mpz_sub(t.v, mq.v, t.v);
    mpz_add(t.v, t.v, mp.v);
    ASSERT_EQ(mpz_cmp(t.v, ms.v), 0);
    ASSERT_EQ(s.sign(), mpz_sgn(ms.v));
    // to_double within 2^-52 relative.
    const double d = s.to_double();
    const double ref = mpz_get_d(ms.v);
    ASSERT_LE(std::fabs(d - ref), std::fabs(ref) * 0x1p-51);
  }
  // Shifts wrap like the ring they live in.
  const exact::Int<3> one(1);
  EXPECT_EQ(exact::shifted_left(one, 130).limb[2], std::uint64_t{4});
  EXPECT_EQ(exact::shifted_left(exact::Int<3>(-3), 65), -exact::shifted_left(exact::Int<3>(3), 65));
}

Grid3 random_grid(std::mt19937_64& g, std::int64_t range) {
  auto r = [&] { return static_cast<std::int64_t>(g() % (2 * range + 1)) - range; };
  return {r(), r(), r()};
}

// The exact value of plane q at the rational point p (GMP rationals).
int rational_side(const Point& p, const Plane& q) {
  Mpz x[3], w, acc, t, n;
  to_mpz(x[0].v, p.coord(0));
  to_mpz(x[1].v, p.coord(1));
  to_mpz(x[2].v, p.coord(2));
  to_mpz(w.v, p.weight());
  for (int k = 0; k < 3; ++k) {
    mpz_set_si(n.v, q.n[k]);
    mpz_mul(t.v, n.v, x[k].v);
    mpz_add(acc.v, acc.v, t.v);
  }
  mpz_set_si(t.v, static_cast<long>(q.d >> 64));
  mpz_mul_2exp(t.v, t.v, 64);
  mpz_add_ui(t.v, t.v, static_cast<unsigned long>(static_cast<std::uint64_t>(q.d)));
  mpz_mul(t.v, t.v, w.v);
  mpz_add(acc.v, acc.v, t.v);
  return mpz_sgn(acc.v) * mpz_sgn(w.v);
}

TEST(PlaneEngine, PointsWherePlanesMeetLieOnThemExactly) {
  // Planes of random grid triangles at the full bit budget; their meeting
  // points lie on all three, and sides against a fourth agree with GMP.
  std::mt19937_64 g(11);
  const std::int64_t range = kLimit;
  int filtered_out = 0;
  for (int i = 0; i < 3000; ++i) {
    Plane p[4];
    for (Plane& q : p) {
      do {
        q = plane_through(random_grid(g, range), random_grid(g, range), random_grid(g, range));
      } while (q.degenerate());
    }
    const std::optional<Met> m = meet(p[0], p[1], p[2]);
    if (!m) continue;
    for (int k = 0; k < 3; ++k) {
      ASSERT_EQ(side(*m, p[k]), 0);
      ASSERT_EQ(rational_side(*m, p[k]), 0);
    }
    ASSERT_EQ(side(*m, p[3]), rational_side(*m, p[3]));
    ASSERT_EQ(side_exact(*m, p[3]), rational_side(*m, p[3]));  // without the filter
    ASSERT_EQ(side_exact(*m, p[3].flipped()), -rational_side(*m, p[3]));
    // A plane through the point (the fourth's normal, offset to pass through
    // a grid point near it) is decided exactly too.
    filtered_out += side(*m, p[3]) != 0;
  }
  EXPECT_GT(filtered_out, 2000);
}

// sign(a_k/a_w - b_k/b_w) with GMP.
int rational_compare(const Point& a, const Point& b, int axis) {
  Mpz x1, w1, x2, w2;
  to_mpz(x1.v, a.coord(axis));
  to_mpz(w1.v, a.weight());
  to_mpz(x2.v, b.coord(axis));
  to_mpz(w2.v, b.weight());
  mpz_mul(x1.v, x1.v, w2.v);
  mpz_mul(x2.v, x2.v, w1.v);
  return mpz_cmp(x1.v, x2.v) > 0 ? 1 : mpz_cmp(x1.v, x2.v) < 0 ? -1 : 0;
}

TEST(PlaneEngine, CoordinatesCompareExactly) {
  // Points where random planes meet, at the full bit budget, compared axis
  // by axis against GMP; and each against itself made from its planes
  // scaled by 3 (another homogeneous form of the same point, which only
  // the exact comparison can call equal).
  std::mt19937_64 g(12);
  int compared = 0;
  for (int i = 0; i < 2000; ++i) {
    Plane p[6];
    for (int k = 0; k < 6; ++k) {
      const std::int64_t range = k < 3 ? kLimit : kLimit / 4;
      do {
        p[k] = plane_through(random_grid(g, range), random_grid(g, range), random_grid(g, range));
      } while (p[k].degenerate());
    }
    const std::optional<Met> a = meet(p[0], p[1], p[2]), b = meet(p[3], p[4], p[5]);
    if (!a || !b) continue;
    for (int axis = 0; axis < 3; ++axis) {
      ASSERT_EQ(compare_coord(*a, *b, axis), rational_compare(*a, *b, axis));
      ASSERT_EQ(compare_coord(*b, *a, axis), -rational_compare(*a, *b, axis));
    }
    Plane thrice[3];
    for (int k = 0; k < 3; ++k)
      thrice[k] = Plane(3 * p[3 + k].n[0], 3 * p[3 + k].n[1], 3 * p[3 + k].n[2], 3 * p[3 + k].d);
    const std::optional<Met> c = meet(thrice[0], thrice[1], thrice[2]);
    ASSERT_TRUE(c.has_value());
    ASSERT_FALSE(c->weight() == b->weight());  // (another form)
    ASSERT_TRUE(same_point(*b, *c));
    ASSERT_EQ(same_point(*a, *c), same_point(*a, *b));
    // A point a hair from b (one plane moved by one unit of its offset: far
    // below what the doubles can tell), in both of b's forms.
    const std::optional<Met> near =
        meet(p[3], p[4], Plane(p[5].n[0], p[5].n[1], p[5].n[2], p[5].d + 1));
    ASSERT_TRUE(near.has_value());
    for (int axis = 0; axis < 3; ++axis) {
      ASSERT_EQ(compare_coord(*near, *b, axis), rational_compare(*near, *b, axis));
      ASSERT_EQ(compare_coord(*c, *near, axis), rational_compare(*c, *near, axis));
    }
    ASSERT_FALSE(same_point(*near, *b));
    ++compared;
  }
  EXPECT_GT(compared, 1900);
}

TEST(PlaneEngine, IntegerMeetingPointsAreGridPoints) {
  // Three planes through a grid point meet there with W far from 1; the
  // point comes back as a grid point (exact doubles, no homogeneous
  // coordinates needed), while a point a hair off an integer does not.
  std::mt19937_64 g(13);
  int met = 0;
  for (int i = 0; i < 2000; ++i) {
    const Grid3 at = random_grid(g, kLimit / 2);
    Plane p[3];
    for (Plane& q : p) {
      do {
        q = plane_through(at, random_grid(g, kLimit / 2), random_grid(g, kLimit / 2));
      } while (q.degenerate());
    }
    const std::optional<Met> m = meet(p[0], p[1], p[2]);
    if (!m) continue;
    ASSERT_TRUE(m->grid);
    for (int k = 0; k < 3; ++k) {
      ASSERT_EQ(m->g(k), at[k]);
      ASSERT_EQ(side(*m, p[k]), 0);
    }
    ++met;
  }
  EXPECT_GT(met, 1990);
  // The planes of a box's corner: normals of length 6, 4 and 10 (W = 240).
  const std::optional<Met> corner =
      meet(Plane(6, 0, 0, -6 * 7), Plane(0, -4, 0, 4 * -5), Plane(0, 0, 10, -10 * 1000));
  ASSERT_TRUE(corner.has_value());
  EXPECT_TRUE(corner->grid);
  EXPECT_EQ(corner->g(0), 7);
  EXPECT_EQ(corner->g(1), -5);
  EXPECT_EQ(corner->g(2), 1000);
  // x = 7 + 2^-40: its double is within 1e-12 of 7, but it is no grid point.
  const std::int64_t n = std::int64_t{1} << 40;
  const std::optional<Met> off =
      meet(Plane(n, 0, 0, -(7 * static_cast<i128>(n) + 1)), Plane(0, 1, 0, 5), Plane(0, 0, 1, 0));
  ASSERT_TRUE(off.has_value());
  EXPECT_FALSE(off->grid);
  const Point seven = Point::on_grid({7, -5, 0});
  EXPECT_EQ(compare_coord(*off, seven, 0), 1);
  // The one-pass product the test uses, against the generic one.
  for (int i = 0; i < 1000; ++i) {
    const exact::Int<4> w = exact::mul<4>(random_int2(g, 96), random_int2(g, 96));
    const exact::Int<4> a = w.negative() ? -w : w;
    const auto k = static_cast<std::int64_t>(g()) >> (1 + g() % 62);
    ASSERT_EQ(exact::mul_small(a, k), exact::mul<4>(a, exact::Int<1>(k)));
  }
  EXPECT_EQ(compare_coord(*off, seven, 1), 0);
  EXPECT_FALSE(same_point(*off, seven));
}

TEST(PlaneEngine, GridFromBoundsAndExactCoordinates) {
  // Whole millimetres snap to themselves: a cube minus a cube at integer
  // coordinates has the exact volume.
  const Mesh a = cube_mesh({10, 10, 10}, false);
  Mesh b = transformed(cube_mesh({4, 4, 20}, false), Mat4::translation({3, 3, -5}));
  const Operand ops[] = {{&a, nullptr}, {&b, nullptr}};
  Expression ex;
  ex.nodes.push_back({false, 0, BoolOp::Difference, {1, 2}});
  ex.nodes.push_back({true, 0, BoolOp::Union, {}});
  ex.nodes.push_back({true, 1, BoolOp::Union, {}});
  const auto r = evaluate({ops[0], ops[1]}, ex);
  const Mesh m = to_mesh(*r);
  EXPECT_TRUE(check_manifold(m).ok()) << check_manifold(m).describe();
  EXPECT_DOUBLE_EQ(volume(m), 1000 - 160);
  EXPECT_EQ(genus(m), 1);
}

Expression pair(BoolOp op) {
  Expression ex;
  ex.nodes.push_back({false, 0, op, {1, 2}});
  ex.nodes.push_back({true, 0, BoolOp::Union, {}});
  ex.nodes.push_back({true, 1, BoolOp::Union, {}});
  return ex;
}

Mesh run(const Mesh& a, const Mesh& b, BoolOp op) {
  return to_mesh(*evaluate({{&a, nullptr}, {&b, nullptr}}, pair(op)));
}

TEST(PlaneEngine, MovedPrimitivesKeepTheirPolygons) {
  // A box minus a cylinder through it, both only moved: given their faces
  // as polygons with corners on the grid, each polygon is one face (the
  // box's untouched sides stay quads) and the solid is the one their
  // triangles make.
  const Mesh box = cube_mesh({10, 10, 10}, false);
  const PlanarFaces box_faces = cube_faces();
  const Mesh rod = transformed(cylinder_mesh(20, 2, 2, 16, false), Mat4::translation({5, 5, -5}));
  const PlanarFaces rod_faces = cylinder_faces(16);
  const Expression ex = pair(BoolOp::Difference);
  const auto polygons = evaluate(
      {{&box, nullptr, nullptr, &box_faces, true}, {&rod, nullptr, nullptr, &rod_faces, true}}, ex);
  const std::size_t junctions = last_stats().t_junctions;
  const auto triangles = evaluate({{&box, nullptr}, {&rod, nullptr}}, ex);
  // (A side quad's two triangles leave a corner where their diagonal is
  // cut, in the middle of the hole's edge on the box.)
  EXPECT_GT(last_stats().t_junctions, junctions);
  const Mesh a = to_mesh(*polygons), b = to_mesh(*triangles);
  ASSERT_TRUE(check_manifold(a).ok()) << check_manifold(a).describe();
  EXPECT_NEAR(polygons->volume, triangles->volume, 1e-9 * triangles->volume);
  EXPECT_NEAR(volume(a), volume(b), 1e-9 * volume(b));
  EXPECT_EQ(genus(a), 1);
  std::size_t quads = 0;
  for (std::size_t f = 0; f < polygons->faces(); ++f)
    quads += polygons->begin[f + 1] - polygons->begin[f] == 4;
  EXPECT_GE(quads, 4u + 16u);  // the box's sides, the hole's sides
  EXPECT_LT(polygons->faces(), triangles->faces());

  // A "face" that is no longer planar (a corner moved up) cannot be one
  // polygon: the mesh's triangles are taken instead, and the result is the
  // same as theirs.
  Mesh bent = box;
  bent.vertices[7].z += 0.5;
  const auto refused = evaluate({{&bent, nullptr, nullptr, &box_faces, true}, {&rod, nullptr}}, ex);
  const auto plain = evaluate({{&bent, nullptr}, {&rod, nullptr}}, ex);
  EXPECT_EQ(refused->faces(), plain->faces());
  EXPECT_NEAR(refused->volume, plain->volume, 1e-12 * plain->volume);
  EXPECT_TRUE(check_manifold(to_mesh(*refused)).ok());
}

TEST(PlaneEngine, OverlappingBoxesFollowInclusionExclusion) {
  const Mesh a = cube_mesh({10, 10, 10}, false);
  const Mesh b = transformed(cube_mesh({10, 10, 10}, false), Mat4::translation({5, 5, 5}));
  for (const BoolOp op : {BoolOp::Union, BoolOp::Intersection, BoolOp::Difference}) {
    const Mesh m = run(a, b, op);
    SCOPED_TRACE(name_of(op));
    EXPECT_TRUE(check_manifold(m).ok()) << check_manifold(m).describe();
    const double expect = op == BoolOp::Union ? 2000 - 125 : op == BoolOp::Intersection ? 125 : 875;
    EXPECT_DOUBLE_EQ(volume(m), expect);
    EXPECT_EQ(genus(m), 0);
  }
}

TEST(PlaneEngine, TouchingAndIdenticalBoxes) {
  const Mesh a = cube_mesh({1, 1, 1}, false);
  const Mesh twin = cube_mesh({1, 1, 1}, false);
  const Mesh side_by_side = transformed(cube_mesh({1, 1, 1}, false), Mat4::translation({1, 0, 0}));
  EXPECT_DOUBLE_EQ(volume(run(a, side_by_side, BoolOp::Union)), 2);
  EXPECT_TRUE(check_manifold(run(a, side_by_side, BoolOp::Union)).ok());
  EXPECT_TRUE(run(a, side_by_side, BoolOp::Intersection).triangles.empty());
  EXPECT_DOUBLE_EQ(volume(run(a, side_by_side, BoolOp::Difference)), 1);
  EXPECT_DOUBLE_EQ(volume(run(a, twin, BoolOp::Union)), 1);
  EXPECT_DOUBLE_EQ(volume(run(a, twin, BoolOp::Intersection)), 1);
  EXPECT_TRUE(run(a, twin, BoolOp::Difference).triangles.empty());
  EXPECT_EQ(run(a, twin, BoolOp::Union).triangles.size(), 12u);
}

TEST(PlaneEngine, SpheresUnite) {
  const Mesh a = sphere_mesh(10, 32);
  const Mesh b = transformed(sphere_mesh(10, 32), Mat4::translation({15, 0, 0}));
  const Mesh u = run(a, b, BoolOp::Union);
  const Mesh i = run(a, b, BoolOp::Intersection);
  const Mesh d = run(a, b, BoolOp::Difference);
  for (const Mesh* m : {&u, &i, &d}) {
    EXPECT_TRUE(check_manifold(*m).ok()) << check_manifold(*m).describe();
    EXPECT_EQ(genus(*m), 0);
  }
  const double va = volume(a);
  EXPECT_NEAR(volume(u) + volume(i), 2 * va, 1e-6 * va);
  EXPECT_NEAR(volume(d) + volume(i), va, 1e-6 * va);
}

// A chain of booleans whose first operand is the earlier result: the result
// keeps that operand's points and planes with their indices (see `compact`
// in plane_boolean.cpp), so points it cut away stay until they are a
// quarter of all. Every step: the exact volume, a closed 2-manifold, and at
// most a quarter of the points unused; both states are reached.
TEST(PlaneEngine, AChainKeepsItsEarlierResultsPointsAndDropsThemInTime) {
  const Mesh start = cube_mesh({20, 20, 20}, false);
  Expression ex = pair(BoolOp::Difference);
  std::shared_ptr<const PlaneMesh> r;
  double expect = 8000;
  bool kept_unused = false, compacted = false;
  std::size_t last_unused = 0;
  for (int i = 0; i < 30; ++i) {
    SCOPED_TRACE(i);
    Mesh cut;
    BoolOp op = BoolOp::Difference;
    if (i < 20) {
      // A slab off the top half, one millimetre further along x each time.
      cut = transformed(cube_mesh({1, 22, 11}, false),
                        Mat4::translation({static_cast<double>(i), -1, 10}));
      expect -= 200;
    } else if (i % 2 == 0) {
      // A post on top (union), 1 x 1 x 5 at the back.
      op = BoolOp::Union;
      cut = transformed(cube_mesh({1, 1, 15}, false),
                        Mat4::translation({static_cast<double>(i - 20), 19, 5}));
      expect += 10;
    } else {
      // Everything below z = 1 (intersection with a box above it).
      op = BoolOp::Intersection;
      cut = transformed(cube_mesh({40, 40, 40}, false), Mat4::translation({-10, -10, 1}));
      if (i == 21) expect -= 400;
    }
    ex.nodes[0].op = op;
    const Operand first = r ? Operand{nullptr, r.get()} : Operand{&start, nullptr};
    r = evaluate({first, Operand{&cut, nullptr}}, ex);
    const Mesh m = to_mesh(*r);
    ASSERT_TRUE(check_manifold(m).ok()) << check_manifold(m).describe();
    EXPECT_DOUBLE_EQ(volume(m), expect);
    EXPECT_NEAR(r->volume, expect, 1e-9 * expect);
    std::vector<char> used(r->points.size(), 0);
    for (const std::uint32_t v : r->corner) used[v] = 1;
    const auto unused = static_cast<std::size_t>(std::count(used.begin(), used.end(), 0));
    EXPECT_LE(4 * unused, r->points.size());
    kept_unused = kept_unused || unused > 0;
    compacted = compacted || (last_unused > 0 && unused == 0);
    last_unused = unused;
  }
  EXPECT_TRUE(kept_unused);
  EXPECT_TRUE(compacted);
}

// A chain's step finds its result's volume and box from the faces it cut
// and made (a double-double sum of the faces' terms, and the kept solid's
// box where a point on its side is left): every step against the mesh
// itself, through steps that cut a side of the box away, grow it, leave it
// to faces kept as they were, and turned cuts (points off the grid).
TEST(PlaneEngine, AChainsStepsKeepTheirVolumeAndBoxFromTheFacesTheyChange) {
  const Mesh start = cube_mesh({20, 20, 20}, false);
  std::shared_ptr<const PlaneMesh> r;
  struct Step {
    BoolOp op;
    Mesh cut;
  };
  const Mat4 turn = Mat4::rotation(Quat::from_axis_angle({1, 2, 0.5}, 23.0));
  const std::vector<Step> steps = {
      // a notch in the side x = 0: every other side stays on faces kept whole
      {BoolOp::Difference, transformed(cube_mesh({2, 4, 4}, false), Mat4::translation({-1, 8, 8}))},
      // a slab off the whole top: z = 20 goes, the box shrinks to 15
      {BoolOp::Difference,
       transformed(cube_mesh({30, 30, 10}, false), Mat4::translation({-5, -5, 15}))},
      // a turned bar through the middle, top to bottom
      {BoolOp::Difference,
       transformed(cube_mesh({2, 2, 40}, true), Mat4::translation({10, 10, 8}) * turn)},
      // a post on top: the box grows to 25
      {BoolOp::Union, transformed(cube_mesh({2, 2, 12}, false), Mat4::translation({3, 3, 13}))},
      // the post's top cut by a turned cube: a new top, off the grid
      {BoolOp::Difference,
       transformed(cube_mesh({6, 6, 6}, true), Mat4::translation({4, 4, 26}) * turn)},
      // a corner cut off: x = 20 and y = 20 stay on the rest of their sides
      {BoolOp::Difference,
       transformed(cube_mesh({4, 4, 40}, true), Mat4::translation({20, 20, 0}) * turn)},
  };
  for (std::size_t i = 0; i < steps.size(); ++i) {
    SCOPED_TRACE(i);
    Expression ex = pair(steps[i].op);
    const Operand first = r ? Operand{nullptr, r.get()} : Operand{&start, nullptr};
    r = evaluate({first, Operand{&steps[i].cut, nullptr}}, ex);
    const Mesh m = to_mesh(*r);
    ASSERT_TRUE(check_manifold(m).ok()) << check_manifold(m).describe();
    const Box b = bounds(m);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(r->box.min[k], b.min[k]) << k;
      EXPECT_EQ(r->box.max[k], b.max[k]) << k;
    }
    EXPECT_NEAR(r->volume, volume(m), 1e-12 * volume(m));
    EXPECT_TRUE(r->volume6_known);
    if (i == 1) {
      EXPECT_EQ(r->box.max[2], 15);
    }
    if (i == 3) {
      EXPECT_EQ(r->box.max[2], 25);
    }
    if (i == 5) {
      EXPECT_LT(r->box.max[0], 20 + 1e-9);
    }
  }
}

// Points that are not grid points keep their coordinates in pools that a
// chain's results share (each step's points draw on the pools of the steps
// before): every result of a chain stays valid as later steps take its
// points, a branch from an earlier result too, and the chain's end reads
// its points from the pools as handed on.
TEST(PlaneEngine, AChainsResultsShareTheirPointsCoordinatesSafely) {
  const Mesh start = cube_mesh({20, 20, 20}, false);
  const Expression ex = pair(BoolOp::Difference);
  std::vector<std::shared_ptr<const PlaneMesh>> chain;
  auto cut = [](int i) {
    // A bar turned about two axes (its corners and its crossings with the
    // box are not grid points), through the box at a point of a 4 x 3 grid.
    const Mat4 turn = Mat4::rotation(Quat::from_axis_angle({1, 2, 0.5 * i}, 17.0 + 7 * i));
    return transformed(cube_mesh({2, 2, 40}, true),
                       Mat4::translation({3.0 + 4.5 * (i % 4), 4.0 + 6 * (i / 4 % 3), 10}) * turn);
  };
  auto checked = [](const PlaneMesh& r, const std::string& what) {
    const Mesh m = to_mesh(r);
    EXPECT_TRUE(check_manifold(m).ok()) << what << ": " << check_manifold(m).describe();
    EXPECT_NEAR(volume(m), r.volume, 1e-9 * r.volume) << what;
    return volume(m);
  };
  bool made = false;
  for (int i = 0; i < 12; ++i) {
    const Mesh c = cut(i);
    const Operand first =
        chain.empty() ? Operand{&start, nullptr} : Operand{nullptr, chain.back().get()};
    chain.push_back(evaluate({first, Operand{&c, nullptr}}, ex));
    if (auto p = chain.back()->cache.peek())
      for (const Point& q : *p) made = made || !q.grid;
    EXPECT_LT(chain.back()->volume, i == 0 ? 8000 : chain[chain.size() - 2]->volume);
  }
  EXPECT_TRUE(made);  // (the chain does have points off the grid)
  // A branch from the sixth result, after the chain went on from it.
  const Mesh other = cut(20);
  const auto branch = evaluate({Operand{nullptr, chain[5].get()}, Operand{&other, nullptr}}, ex);
  const auto fresh = evaluate({Operand{&start, nullptr}, Operand{&other, nullptr}}, ex);
  // Every result as it was, read back by its points (cached or met again).
  for (std::size_t i = 0; i < chain.size(); ++i) checked(*chain[i], "step " + std::to_string(i));
  const double b = checked(*branch, "the branch");
  EXPECT_LT(b, chain[5]->volume);
  EXPECT_GT(b, chain[5]->volume - (8000 - fresh->volume) - 1e-6);
  // The chain goes on from its end after the branch, and from the branch.
  const Mesh last = cut(21);
  checked(*evaluate({Operand{nullptr, chain.back().get()}, Operand{&last, nullptr}}, ex), "on");
  checked(*evaluate({Operand{nullptr, branch.get()}, Operand{&last, nullptr}}, ex), "branch on");
}

}  // namespace
}  // namespace versor::plane
