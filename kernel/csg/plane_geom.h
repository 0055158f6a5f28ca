// Plane-based integer geometry: the exact predicates of the boolean engine
// (private to the kernel; docs/engine.md describes the whole engine).
//
// Every input vertex lies on one integer grid with |coordinate| < 2^B,
// B = kBits = 30. Every plane the engine uses is a plane of three grid
// points or a plane through a grid edge perpendicular to a coordinate plane,
// so that (differences of coordinates < 2^31)
//   |n_k| < 2^63     n = (b - a) × (c - a)                 int64
//   |d|   < 2^95     d = -n·a (it passes through the box)   int128
// and every vertex the engine makes is where three such planes meet, in
// homogeneous integer coordinates (X, Y, Z, W), W > 0 (Cramer's rule; the
// cross products of normals are below 2^127):
//   |W|  <= 3·2^63·2^127 < 2^192        det[n1 n2 n3]              Coord (256)
//   |X|  <= 3·2^95·2^127 < 2^224        d1 (n2 × n3) + ...         Coord
// and the predicates are signs of
//   side of (X:W) to (n, d):   n·X + d·W       < 3·2^287 + 2^287   Side  (320)
//   ray crossing (see below):  nx·L - lx·S     < 2·2^63·2^289      Cross (384)
//   coordinate order:          X1·W2 - X2·W1   < 2·2^416           Order (448)
// A plane keeps these bounds as long as it passes through some point of the
// box, whatever grid it was first made on (see plane_boolean.cpp, rescaling).
// Each predicate first evaluates in double with an error bound and falls
// back to the integers only when the sign is uncertain.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <new>
#include <optional>
#include <vector>

#include "csg/exact_int.h"

namespace versor::plane {

using exact::i128;
using exact::Int;

inline constexpr int kBits = 30;  // |grid coordinate| < 2^kBits
inline constexpr std::int64_t kLimit = (std::int64_t{1} << kBits) - 2;  // the largest snapped to

using Coord = Int<4>;  // homogeneous coordinates of a point
using Side = Int<5>;   // the value of a plane at a point
using Cross = Int<6>;  // a ray crossing's sign
using Order = Int<7>;  // a comparison of two points' coordinates

// Relative error bound of the double filters (a few units in the last place
// of the sum of absolute terms; see side()).
inline constexpr double kFilter = 4e-15;

inline int sgn(i128 v) {
  return (v > 0) - (v < 0);
}
inline int sgn(double v) {
  return (v > 0) - (v < 0);
}

// An int128 aligned as its two halves are: a Plane is 48 bytes, not 80
// (with 16-byte alignment it padded after n and after the doubles). GCC's
// aligned attribute may lower a typedef's alignment; x86-64 loads it as two
// words either way.
__extension__ typedef __int128 i128_8 __attribute__((aligned(8)));

struct Plane {
  // n·p + d = 0; the positive side is where n points.
  std::int64_t n[3] = {0, 0, 0};
  i128_8 d = 0;
  double dd = 0;  // the nearest double to d (for filters; the normal's are dn())

  Plane() = default;
  Plane(std::int64_t nx, std::int64_t ny, std::int64_t nz, i128 d_)
      : n{nx, ny, nz}, d(d_), dd(static_cast<double>(d_)) {}
  // The nearest double to n[k] (converted when asked: keeping three doubles
  // made every plane 24 bytes larger, and a scene has four per triangle).
  double dn(int k) const { return static_cast<double>(n[k]); }
  Plane flipped() const { return Plane(-n[0], -n[1], -n[2], -d); }
  bool degenerate() const { return n[0] == 0 && n[1] == 0 && n[2] == 0; }
  // The axis of the largest normal component (the plane projects best
  // along it).
  int dominant_axis() const {
    const auto a = [](std::int64_t v) { return v < 0 ? -v : v; };
    int k = 0;
    if (a(n[1]) > a(n[k])) k = 1;
    if (a(n[2]) > a(n[k])) k = 2;
    return k;
  }
};
static_assert(sizeof(Plane) == 48);

using Grid3 = std::array<std::int64_t, 3>;

// A plane's coefficients alone, as results store them (40 bytes; Plane
// adds the doubles its filters use).
struct PlaneCoefs {
  std::int64_t n[3];
  std::int64_t d_hi;
  std::uint64_t d_lo;
  static PlaneCoefs of(const Plane& p) {
    const auto u = static_cast<exact::u128>(p.d);
    return {{p.n[0], p.n[1], p.n[2]},
            static_cast<std::int64_t>(u >> 64),
            static_cast<std::uint64_t>(u)};
  }
  Plane plane() const {
    const auto u = (static_cast<exact::u128>(static_cast<std::uint64_t>(d_hi)) << 64) | d_lo;
    return Plane(n[0], n[1], n[2], static_cast<i128>(u));
  }
};

// The plane through grid points a, b, c (counter-clockwise seen from the
// positive side); degenerate() when they are collinear.
inline Plane plane_through(const Grid3& a, const Grid3& b, const Grid3& c) {
  const std::int64_t u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const std::int64_t v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const std::int64_t n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                             u[0] * v[1] - u[1] * v[0]};
  const i128 d = -(static_cast<i128>(n[0]) * a[0] + static_cast<i128>(n[1]) * a[1] +
                   static_cast<i128>(n[2]) * a[2]);
  return Plane(n[0], n[1], n[2], d);
}

// The plane through grid edge a -> b and perpendicular to the coordinate
// plane of `axis` (its normal is (b - a) × e_axis), oriented so that grid
// point c is on its positive side (c must not lie on it).
inline Plane edge_plane(const Grid3& a, const Grid3& b, int axis, const Grid3& c) {
  const std::int64_t u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  std::int64_t e[3] = {0, 0, 0};
  e[axis] = 1;
  std::int64_t n[3] = {u[1] * e[2] - u[2] * e[1], u[2] * e[0] - u[0] * e[2],
                       u[0] * e[1] - u[1] * e[0]};
  auto at = [&](const Grid3& p) {
    return static_cast<i128>(n[0]) * (p[0] - a[0]) + static_cast<i128>(n[1]) * (p[1] - a[1]) +
           static_cast<i128>(n[2]) * (p[2] - a[2]);
  };
  if (at(c) < 0)
    for (std::int64_t& k : n) k = -k;
  const i128 d = -(static_cast<i128>(n[0]) * a[0] + static_cast<i128>(n[1]) * a[1] +
                   static_cast<i128>(n[2]) * a[2]);
  return Plane(n[0], n[1], n[2], d);
}

// The homogeneous integer coordinates (X, Y, Z, W), W > 0, of a point that
// is not on the grid.
struct Exact {
  Coord x, y, z, w;
};

// A point (X/W, Y/W, Z/W). A grid point (W = 1) has its coordinates exactly
// in its doubles (|c| < 2^30), so its predicates need no filter and it
// needs no Exact; another point's Exact is held out of line, in the
// PointPool of the array that holds the point (48 bytes a point, where
// the coordinates in line made every point 168: a model's grid points are
// most of them).
struct Point {
  double ax = 0, ay = 0, az = 0;  // X/W, ... in grid units (approximately; exactly, when grid)
  const Exact* ex = nullptr;      // not a grid point: its coordinates
  // Bookkeeping of the engine: three planes (indices in the table the point
  // came with) that meet here, for a point that is not on the grid.
  std::array<std::uint32_t, 3> def{~0u, ~0u, ~0u};
  bool grid = false;

  static Point on_grid(const Grid3& c) {
    Point p;
    p.grid = true;
    p.ax = static_cast<double>(c[0]);
    p.ay = static_cast<double>(c[1]);
    p.az = static_cast<double>(c[2]);
    return p;
  }
  double approx(int axis) const { return axis == 0 ? ax : axis == 1 ? ay : az; }
  // A grid point's coordinate (exact: its double holds an integer below 2^53).
  std::int64_t g(int axis) const { return static_cast<std::int64_t>(approx(axis)); }
  // The exact homogeneous coordinates (a grid point's: its own and 1).
  Coord coord(int axis) const {
    if (grid) return Coord(g(axis));
    return axis == 0 ? ex->x : axis == 1 ? ex->y : ex->z;
  }
  Coord weight() const { return grid ? Coord(1) : ex->w; }
};
static_assert(sizeof(Point) == 48);

// A point as meet() makes it, with its coordinates beside it until an array
// takes it (PointPool::home). (A copy points at its own coordinates; a
// Point sliced from it points at these, and lives no longer than they do.)
struct Met : Point {
  Exact e;

  Met() = default;
  Met(const Met& o) : Point(o), e(o.e) { fix(); }
  Met& operator=(const Met& o) {
    Point::operator=(o);
    e = o.e;
    fix();
    return *this;
  }
  // From exact homogeneous coordinates (any sign of W, W != 0).
  static Met homogeneous(Coord x, Coord y, Coord z, Coord w) {
    if (w.negative()) {
      x = -x;
      y = -y;
      z = -z;
      w = -w;
    }
    Met p;
    if (w == Coord(1)) {
      // A grid point after all. (Its coordinates are read back from its
      // doubles, g(): exact below 2^53, and every point the engine keeps
      // lies in the grid's box, below 2^31.)
      p.set_grid({static_cast<std::int64_t>(x.limb[0]), static_cast<std::int64_t>(y.limb[0]),
                  static_cast<std::int64_t>(z.limb[0])});
      return p;
    }
    p.e = {x, y, z, w};
    p.ex = &p.e;
    // Each of X and W to within 2^-53 + 2^-64 of itself (to_double), the
    // quotient rounded once more: X/W within 3.1 · 2^-53 (side() relies on it).
    const double fw = w.to_double();
    p.ax = x.to_double() / fw;
    p.ay = y.to_double() / fw;
    p.az = z.to_double() / fw;
    // Where W divides X, Y and Z the point is a grid point too (three planes
    // of boxes meet at one, with W the product of their normals' lengths):
    // as one, its predicates need neither filter nor 256-bit products. An
    // integer k below 2^31 is within 3.1 · 2^-53 · 2^31 < 1e-6 of X/W's
    // double, and k · W < 2^223 fits (exact below), so the doubles pick the
    // one candidate and the integers decide.
    const double rx = std::nearbyint(p.ax), ry = std::nearbyint(p.ay), rz = std::nearbyint(p.az);
    constexpr double kNear = 1e-6, kRoom = 0x1p31;
    if (std::fabs(p.ax - rx) < kNear && std::fabs(p.ay - ry) < kNear &&
        std::fabs(p.az - rz) < kNear && std::fabs(rx) < kRoom && std::fabs(ry) < kRoom &&
        std::fabs(rz) < kRoom) {
      const auto ix = static_cast<std::int64_t>(rx), iy = static_cast<std::int64_t>(ry),
                 iz = static_cast<std::int64_t>(rz);
      // (The low words first: k · W = X modulo 2^64 is needed, and cheap.)
      auto low = [&w](std::int64_t k) { return static_cast<std::uint64_t>(k) * w.limb[0]; };
      if (low(ix) == x.limb[0] && low(iy) == y.limb[0] && low(iz) == z.limb[0] &&
          exact::mul_small(w, ix) == x && exact::mul_small(w, iy) == y &&
          exact::mul_small(w, iz) == z)
        p.set_grid({ix, iy, iz});
    }
    return p;
  }

 private:
  void fix() { ex = grid ? nullptr : &e; }
  void set_grid(const Grid3& c) {
    Point::operator=(on_grid(c));
    e = {};
  }
};

// The Exacts of an array of points: each point the array takes that is not
// on the grid gets its coordinates copied here, into blocks that never move,
// until the pool goes. (An empty pool allocates nothing: every split face
// has one, where a std::deque allocates its first block when made, about
// 600 bytes for each of a sphere grid's 13,700 split faces.)
class PointPool {
 public:
  Point home(const Point& p) {
    if (p.grid) return p;
    if (used_ == room_) {
      room_ = room_ == 0 ? 8 : std::min<std::size_t>(2 * room_, 1024);
      blocks_.emplace_back(new Slot[room_]);
      used_ = 0;
    }
    Exact* e = new (&blocks_.back()[used_++]) Exact(*p.ex);
    ++size_;
    Point q = p;
    q.ex = e;
    return q;
  }
  // Room for n more in the last block (a new block of n, if it has less).
  void reserve(std::size_t n) {
    if (room_ - used_ >= n || n == 0) return;
    room_ = n;
    blocks_.emplace_back(new Slot[room_]);
    used_ = 0;
  }
  // The coordinates of `points`, which are all the points that draw on this
  // pool, moved into one block of their number (blocks that grow by
  // doubling leave up to half of the last one unused).
  void shrink(std::vector<Point>& points) {
    std::size_t n = 0;
    for (const Point& p : points) n += !p.grid;
    if (blocks_.size() <= 1 && used_ == n) return;
    std::unique_ptr<Slot[]> one(new Slot[n]);
    std::size_t k = 0;
    for (Point& p : points) {
      if (p.grid) continue;
      p.ex = new (&one[k++]) Exact(*p.ex);
    }
    blocks_.clear();
    blocks_.push_back(std::move(one));
    room_ = used_ = size_ = n;
  }
  // The coordinates held (of points dropped since, too).
  std::size_t size() const { return size_; }

 private:
  // Room for an Exact, left as it is until one is put there (a block's
  // unused room is not touched: fresh pages cost a fault each).
  struct Slot {
    alignas(Exact) unsigned char bytes[sizeof(Exact)];
  };
  std::vector<std::unique_ptr<Slot[]>> blocks_;
  std::size_t used_ = 0, room_ = 0, size_ = 0;
};
// The pools an array of points draws on (kept alive with it).
using PointPools = std::vector<std::shared_ptr<PointPool>>;

// Where three planes meet; none when their normals are linearly dependent.
std::optional<Met> meet(const Plane& a, const Plane& b, const Plane& c);

// The side of p relative to q: +1 (where n points), 0 (on it), -1.
int side_exact(const Point& p, const Plane& q);
inline int side(const Point& p, const Plane& q) {
  if (p.grid) {
    return sgn(static_cast<i128>(q.n[0]) * p.g(0) + static_cast<i128>(q.n[1]) * p.g(1) +
               static_cast<i128>(q.n[2]) * p.g(2) + q.d);  // below 2^96: exact
  }
  const double t0 = q.dn(0) * p.ax, t1 = q.dn(1) * p.ay, t2 = q.dn(2) * p.az;
  // The sign of n·X + d·W is that of n·(X/W) + d (W > 0). Each term below is
  // within 5.2 · 2^-53 of its exact value (X/W to 3.1 units of 2^-53, n_k and
  // d rounded to doubles, the product rounded) and the sum adds 3 more of
  // the sum of their sizes: 9.2e-16 of it in all, under kFilter.
  const double s = (t0 + t1) + (t2 + q.dd);
  const double bound =
      kFilter * ((std::fabs(t0) + std::fabs(t1)) + (std::fabs(t2) + std::fabs(q.dd)));
  if (s > bound) return 1;
  if (s < -bound) return -1;
  return side_exact(p, q);
}

// n_q · m for a direction m (|m_k| < 2^63): the derivative of q along m.
// (Each product is below 2^126; the sum of three needs more than 128 bits.)
int dot_sign(const std::int64_t a[3], const std::int64_t b[3]);
inline int dot_sign(const Plane& q, const std::int64_t m[3]) {
  return dot_sign(q.n, m);
}

// A point moved by symbolic infinitesimals, ε > 0 tending to 0:
//   v + ε (v1 - v) + ε² (v2 - v) + ε³ m.
// With v1 and v2 the neighbours of a convex corner v of a polygon and m its
// normal, this is a point inside the polygon and just in front of it: the
// signs of affine functions there are decided lexicographically, so no
// predicate on it is ever zero (unless the function vanishes on v, v1, v2
// and along m, which for the planes used never happens).
struct Perturbed {
  const Point* v;
  const Point* v1;
  const Point* v2;
  std::int64_t m[3];
};
inline int side(const Perturbed& p, const Plane& q) {
  if (const int s = side(*p.v, q)) return s;
  if (const int s = side(*p.v1, q)) return s;
  if (const int s = side(*p.v2, q)) return s;
  return dot_sign(q, p.m);
}

// Winding contribution of a convex polygon (supporting plane `s`, edge
// planes `edges` with the inside positive) to a ray from `o` along +x:
// +1 when the ray leaves through it (n_x > 0), -1 when it enters, 0 when it
// misses. Exact for the perturbed origin, so every ray is generic.
int ray_crossing(const Perturbed& o, const Plane& s, const Plane* const* edges, int count);

// Exact comparison of the coordinate `axis` of two points: sign(a - b).
int compare_coord(const Point& a, const Point& b, int axis);
bool same_point(const Point& a, const Point& b);

}  // namespace versor::plane
