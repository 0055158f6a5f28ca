#include "csg/plane_geom.h"

namespace versor::plane {
namespace {

// n·X + d·W exactly (see the header for the bound: it fits in 320 bits, so
// its value modulo 2^320 is it). Column by column: each product of a 64-bit
// word of one factor and a 64-bit word of the other is below 2^127 in size
// (or, for two unsigned words, split in two), and adds its low word to its
// column and its signed high word to the next; the columns (a few words
// each) then carry into one another. The generic product, which negated
// its operands and its result, took 600 instructions a call here: 4.6% of
// a plate's run (the exact side of a point on a plane it was not made
// from has no shortcut).
Side value(const Point& p, const Plane& q) {
  i128 c[5] = {0, 0, 0, 0, 0};
  auto put = [&c](int j, i128 product) {  // product · 2^(64 j), j <= 3
    c[j] += static_cast<i128>(static_cast<std::uint64_t>(product));
    c[j + 1] += product >> 64;  // (arithmetic: the high word with its sign)
  };
  auto term = [&put](std::int64_t n, const Coord& x) {  // x's top word is signed
    for (int i = 0; i < 3; ++i) put(i, static_cast<i128>(n) * static_cast<i128>(x.limb[i]));
    put(3, static_cast<i128>(n) * static_cast<std::int64_t>(x.limb[3]));
  };
  const Exact& e = *p.ex;  // (p is not a grid point)
  term(q.n[0], e.x);
  term(q.n[1], e.y);
  term(q.n[2], e.z);
  // d·W, d = hi·2^64 + lo (lo unsigned).
  const auto ud = static_cast<exact::u128>(static_cast<i128>(q.d));
  const auto lo = static_cast<std::uint64_t>(ud);
  const auto hi = static_cast<std::int64_t>(static_cast<i128>(q.d) >> 64);
  for (int i = 0; i < 3; ++i) {
    const exact::u128 u = static_cast<exact::u128>(lo) * e.w.limb[i];  // two unsigned words
    c[i] += static_cast<i128>(static_cast<std::uint64_t>(u));
    c[i + 1] += static_cast<i128>(static_cast<std::uint64_t>(u >> 64));
  }
  put(3, static_cast<i128>(lo) * static_cast<std::int64_t>(e.w.limb[3]));
  for (int i = 0; i < 3; ++i) put(i + 1, static_cast<i128>(hi) * static_cast<i128>(e.w.limb[i]));
  c[4] += static_cast<i128>(hi) * static_cast<std::int64_t>(e.w.limb[3]);  // (its low word counts)
  Side r;
  for (int j = 0; j < 4; ++j) {
    r.limb[j] = static_cast<std::uint64_t>(c[j]);
    c[j + 1] += c[j] >> 64;
  }
  r.limb[4] = static_cast<std::uint64_t>(c[4]);
  return r;
}

// n·p + d at a grid point, exactly (|n·p| < 3·2^93, |d| < 2^95).
i128 grid_value(const Point& p, const Plane& q) {
  return static_cast<i128>(q.n[0]) * p.g(0) + static_cast<i128>(q.n[1]) * p.g(1) +
         static_cast<i128>(q.n[2]) * p.g(2) + q.d;
}

// q at p in double, with a bound on its error.
struct Approx {
  double v, err;
};
Approx approx_value(const Point& p, const Plane& q) {
  if (p.grid) {
    // Exact in i128; the double of it is within half an ulp.
    const double v = static_cast<double>(grid_value(p, q));
    return {v, std::fabs(v) * 0x1p-52};
  }
  // In units of 1/W (the sign and the ratio of two values at p are those of
  // n·X + d·W; see side() for the bound).
  const double t0 = q.dn(0) * p.ax, t1 = q.dn(1) * p.ay, t2 = q.dn(2) * p.az, t3 = q.dd;
  return {(t0 + t1) + (t2 + t3),
          kFilter * ((std::fabs(t0) + std::fabs(t1)) + (std::fabs(t2) + std::fabs(t3)))};
}

// g = nx·L - lx·S at p, exactly (|g| <= 2·2^53·2^244 = 2^298).
Int<5> crossing_value(const Point& p, const Plane& s, const Plane& l) {
  if (p.grid) {
    const Int<3> lv =
        Int<3>::from(static_cast<i128>(l.n[0]) * p.g(0) + static_cast<i128>(l.n[1]) * p.g(1) +
                     static_cast<i128>(l.n[2]) * p.g(2) + l.d);
    const Int<3> sv =
        Int<3>::from(static_cast<i128>(s.n[0]) * p.g(0) + static_cast<i128>(s.n[1]) * p.g(1) +
                     static_cast<i128>(s.n[2]) * p.g(2) + s.d);
    return exact::mul<5>(Int<1>(s.n[0]), lv) - exact::mul<5>(Int<1>(l.n[0]), sv);
  }
  return exact::mul<5>(Int<1>(s.n[0]), value(p, l)) - exact::mul<5>(Int<1>(l.n[0]), value(p, s));
}

int crossing_sign(const Point& p, const Plane& s, const Plane& l) {
  const Approx lv = approx_value(p, l), sv = approx_value(p, s);
  const double a = s.dn(0) * lv.v, b = l.dn(0) * sv.v;
  const double g = a - b;
  const double bound = std::fabs(s.dn(0)) * lv.err + std::fabs(l.dn(0)) * sv.err +
                       (std::fabs(a) + std::fabs(b)) * 0x1p-51;
  if (g > bound) return 1;
  if (g < -bound) return -1;
  return crossing_value(p, s, l).sign();
}

// The sign of g = nx·L - lx·S at the perturbed point.
int crossing_sign(const Perturbed& o, const Plane& s, const Plane& l) {
  if (const int c = crossing_sign(*o.v, s, l)) return c;
  if (const int c = crossing_sign(*o.v1, s, l)) return c;
  if (const int c = crossing_sign(*o.v2, s, l)) return c;
  // n_g · m, n_g = nx·n_L - lx·n_S (|n_g| < 2^127, so the dot is below 2^192).
  Int<4> dot;
  for (int k = 0; k < 3; ++k) {
    const i128 ng = static_cast<i128>(s.n[0]) * l.n[k] - static_cast<i128>(l.n[0]) * s.n[k];
    dot += exact::mul<4>(Int<2>::from(ng), Int<1>(o.m[k]));
  }
  return dot.sign();
}

using exact::u128;

// u·v exactly for any 128-bit integers, in 256 bits (|u·v| <= 2^254): the
// unsigned product of their bits, less 2^128 v when u < 0 and 2^128 u when
// v < 0 (two's complement, modulo 2^256). Without the generic product's
// negations and loops, meet() takes half the instructions (it was 6% of a
// sphere grid's run).
[[gnu::always_inline]] inline Coord product(i128 u, i128 v) {
  // (Planes along the axes have zeros in their normals and so in their
  // cross products: a box's corner is mostly products of zero.)
  if (u == 0 || v == 0) return Coord{};
  const auto uu = static_cast<u128>(u), uv = static_cast<u128>(v);
  const auto u0 = static_cast<std::uint64_t>(uu), u1 = static_cast<std::uint64_t>(uu >> 64);
  const auto v0 = static_cast<std::uint64_t>(uv), v1 = static_cast<std::uint64_t>(uv >> 64);
  const u128 p00 = static_cast<u128>(u0) * v0, p01 = static_cast<u128>(u0) * v1;
  const u128 p10 = static_cast<u128>(u1) * v0, p11 = static_cast<u128>(u1) * v1;
  const u128 mid = (p00 >> 64) + static_cast<std::uint64_t>(p01) + static_cast<std::uint64_t>(p10);
  u128 top = p11 + (p01 >> 64) + (p10 >> 64) + (mid >> 64);  // the unsigned product / 2^128
  if (u < 0) top -= uv;
  if (v < 0) top -= uu;
  Coord r;
  r.limb[0] = static_cast<std::uint64_t>(p00);
  r.limb[1] = static_cast<std::uint64_t>(mid);
  r.limb[2] = static_cast<std::uint64_t>(top);
  r.limb[3] = static_cast<std::uint64_t>(top >> 64);
  return r;
}

}  // namespace

std::optional<Met> meet(const Plane& a, const Plane& b, const Plane& c) {
  auto cross = [](const Plane& p, const Plane& q, int k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    return static_cast<i128>(p.n[i]) * q.n[j] - static_cast<i128>(p.n[j]) * q.n[i];
  };
  i128 bc[3], ca[3], ab[3];
  for (int k = 0; k < 3; ++k) {
    bc[k] = cross(b, c, k);
    ca[k] = cross(c, a, k);
    ab[k] = cross(a, b, k);
  }
  const Coord w = product(a.n[0], bc[0]) + product(a.n[1], bc[1]) + product(a.n[2], bc[2]);
  if (w.zero()) return std::nullopt;
  Coord x[3];
  for (int k = 0; k < 3; ++k)
    x[k] = -(product(a.d, bc[k]) + product(b.d, ca[k]) + product(c.d, ab[k]));
  return Met::homogeneous(x[0], x[1], x[2], w);
}

int side_exact(const Point& p, const Plane& q) {
  if (p.grid) return sgn(grid_value(p, q));
  return value(p, q).sign();
}

int dot_sign(const std::int64_t a[3], const std::int64_t b[3]) {
  Int<3> sum;
  for (int k = 0; k < 3; ++k) sum += Int<3>::from(static_cast<i128>(a[k]) * b[k]);
  return sum.sign();
}

int ray_crossing(const Perturbed& o, const Plane& s, const Plane* const* edges, int count) {
  const int nx = sgn(static_cast<i128>(s.n[0]));
  if (nx == 0) return 0;  // parallel to the ray: a generic ray never meets it
  // Ahead: S(o) has the sign opposite to n_x.
  if (side(o, s) != -nx) return 0;
  for (int e = 0; e < count; ++e) {
    // L at the point where the ray meets S has the sign of g·n_x.
    if (crossing_sign(o, s, *edges[e]) * nx <= 0) return 0;
  }
  return nx;
}

int compare_coord(const Point& a, const Point& b, int axis) {
  if (a.grid && b.grid) {
    const std::int64_t u = a.g(axis), v = b.g(axis);
    return (u > v) - (u < v);
  }
  // a_k/a_w - b_k/b_w has the sign of a_k·b_w - b_k·a_w (both w > 0).
  const double l = a.approx(axis), r = b.approx(axis);
  const double scale = std::fabs(l) + std::fabs(r);
  if (l - r > scale * 1e-14) return 1;
  if (r - l > scale * 1e-14) return -1;
  // One W (a point met again from the same three planes, in any order, has
  // the same coordinates: the weld compares such copies by the thousand):
  // the coordinates compare as they are (W > 0).
  if (!a.grid && !b.grid && a.ex->w == b.ex->w) return compare(a.coord(axis), b.coord(axis));
  const Order u = exact::mul<7>(a.coord(axis), b.weight()),
              v = exact::mul<7>(b.coord(axis), a.weight());
  return compare(u, v);
}

bool same_point(const Point& a, const Point& b) {
  if (a.grid && b.grid) return a.ax == b.ax && a.ay == b.ay && a.az == b.az;
  for (int k = 0; k < 3; ++k)
    if (compare_coord(a, b, k) != 0) return false;
  return true;
}

}  // namespace versor::plane
