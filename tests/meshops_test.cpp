// Mesh operations: subdivision face counts and shape, decimation of a dense
// sphere (closed, manifold, close to the original), Taubin smoothing, and
// repair of the corpus in data/repair (written by make_repair_corpus.py).
#include <versor/error.h>
#include <versor/eval.h>
#include <versor/export.h>
#include <versor/geometry.h>
#include <versor/io.h>
#include <versor/meshops.h>
#include <versor/shape.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <tuple>
#include <vector>

#include "support.h"

namespace versor {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = std::numbers::pi;

// ---- reference distance: exact point–triangle distance over a grid -----------------

// Closest point of triangle abc to p (Ericson, Real-Time Collision
// Detection, 5.1.5), by its Voronoi regions.
Vec3 closest_on_triangle(Vec3 p, Vec3 a, Vec3 b, Vec3 c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  }
  const double denom = 1 / (va + vb + vc);
  return a + (vb * denom) * ab + (vc * denom) * ac;
}

// Distance from points to a mesh surface, triangles bucketed in a grid by
// their bounding boxes; a query searches growing shells of cells until no
// closer triangle can remain.
class SurfaceDistance {
 public:
  explicit SurfaceDistance(const Mesh& m) : m_(m), box_(bounds(m)) {
    const Vec3 size = box_.max - box_.min;
    cell_ = std::max({size.x, size.y, size.z}) / 64;
    for (int i = 0; i < 3; ++i) n_[i] = std::max(1, static_cast<int>(std::ceil(size[i] / cell_)));
    cells_.resize(static_cast<std::size_t>(n_[0]) * n_[1] * n_[2]);
    for (std::uint32_t f = 0; f < m.triangles.size(); ++f) {
      Box b;
      for (std::uint32_t v : m.triangles[f]) b.add(m.vertices[v]);
      const auto lo = cell_of(b.min), hi = cell_of(b.max);
      for (int x = lo[0]; x <= hi[0]; ++x)
        for (int y = lo[1]; y <= hi[1]; ++y)
          for (int z = lo[2]; z <= hi[2]; ++z) cells_[index(x, y, z)].push_back(f);
    }
  }

  double operator()(Vec3 p) const {
    const auto c = cell_of(p);
    double best = std::numeric_limits<double>::infinity();
    const int reach = std::max({n_[0], n_[1], n_[2]});
    for (int r = 0; r <= reach; ++r) {
      for (int x = c[0] - r; x <= c[0] + r; ++x) {
        for (int y = c[1] - r; y <= c[1] + r; ++y) {
          for (int z = c[2] - r; z <= c[2] + r; ++z) {
            if (std::max({std::abs(x - c[0]), std::abs(y - c[1]), std::abs(z - c[2])}) != r)
              continue;
            if (x < 0 || y < 0 || z < 0 || x >= n_[0] || y >= n_[1] || z >= n_[2]) continue;
            for (std::uint32_t f : cells_[index(x, y, z)]) {
              const Triangle& t = m_.triangles[f];
              const Vec3 q =
                  closest_on_triangle(p, m_.vertices[t[0]], m_.vertices[t[1]], m_.vertices[t[2]]);
              best = std::min(best, norm(p - q));
            }
          }
        }
      }
      // Everything in shells further out is at least r cells away.
      if (best <= r * cell_) break;
    }
    return best;
  }

 private:
  std::array<int, 3> cell_of(Vec3 p) const {
    std::array<int, 3> c{};
    for (int i = 0; i < 3; ++i) {
      c[i] = std::clamp(static_cast<int>(std::floor((p[i] - box_.min[i]) / cell_)), 0, n_[i] - 1);
    }
    return c;
  }
  std::size_t index(int x, int y, int z) const {
    return (static_cast<std::size_t>(x) * n_[1] + y) * n_[2] + z;
  }
  const Mesh& m_;
  Box box_;
  double cell_;
  int n_[3];
  std::vector<std::vector<std::uint32_t>> cells_;
};

// Points of a mesh for a one-sided distance: vertices, edge midpoints and
// triangle centroids.
std::vector<Vec3> samples(const Mesh& m) {
  std::vector<Vec3> s = m.vertices;
  for (const Triangle& t : m.triangles) {
    const Vec3 a = m.vertices[t[0]], b = m.vertices[t[1]], c = m.vertices[t[2]];
    s.push_back((a + b + c) / 3);
    s.push_back((a + b) / 2);
  }
  return s;
}

double one_sided(const Mesh& from, const Mesh& to) {
  const SurfaceDistance d(to);
  double worst = 0;
  for (Vec3 p : samples(from)) worst = std::max(worst, d(p));
  return worst;
}

double hausdorff(const Mesh& a, const Mesh& b) {
  return std::max(one_sided(a, b), one_sided(b, a));
}

void expect_closed_solid(const Mesh& m) {
  const ManifoldReport r = check_manifold(m);
  EXPECT_TRUE(r.ok()) << r.describe();
  EXPECT_EQ(genus(m), 0);
  EXPECT_GT(volume(m), 0);
}

TEST(Distance, PointTriangleReference) {
  const Vec3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  EXPECT_TRUE(test::near(closest_on_triangle({0.2, 0.2, 5}, a, b, c), {0.2, 0.2, 0}, 1e-15));
  EXPECT_TRUE(test::near(closest_on_triangle({-1, -1, 0}, a, b, c), a, 1e-15));
  EXPECT_TRUE(test::near(closest_on_triangle({1, 1, 0}, a, b, c), {0.5, 0.5, 0}, 1e-15));
  const Mesh cube = cube_mesh({2, 2, 2}, true);
  EXPECT_NEAR(SurfaceDistance(cube)({0, 0, 3}), 2, 1e-12);
  EXPECT_NEAR(SurfaceDistance(cube)({0, 0, 0.25}), 0.75, 1e-12);
}

// ---- subdivision ------------------------------------------------------------------

TEST(Subdivide, LoopQuadruplesFacesEachStep) {
  const Mesh cube = cube_mesh({10, 10, 10}, true);
  for (int k = 1; k <= 4; ++k) {
    const Mesh s = subdivide(cube, {.method = Subdivision::Loop, .iterations = k});
    EXPECT_EQ(s.triangles.size(), 12u * static_cast<std::size_t>(std::pow(4, k))) << k;
    // Euler: V - E + F = 2 with E = 3F/2.
    EXPECT_EQ(s.vertices.size(), s.triangles.size() / 2 + 2) << k;
    expect_closed_solid(s);
  }
}

TEST(Subdivide, Sqrt3TriplesFacesEachStep) {
  const Mesh cube = cube_mesh({10, 10, 10}, true);
  for (int k = 1; k <= 4; ++k) {
    const Mesh s = subdivide(cube, {.method = Subdivision::Sqrt3, .iterations = k});
    EXPECT_EQ(s.triangles.size(), 12u * static_cast<std::size_t>(std::pow(3, k))) << k;
    expect_closed_solid(s);
  }
}

// Each triangle split into 4 at its edge midpoints, the points staying in
// the plane: the same solid, finer.
Mesh split_flat(const Mesh& m) {
  Mesh out;
  out.vertices = m.vertices;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> mid;
  auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
    const auto key = std::minmax(a, b);
    auto [it, fresh] = mid.emplace(key, static_cast<std::uint32_t>(out.vertices.size()));
    if (fresh) out.vertices.push_back((m.vertices[a] + m.vertices[b]) / 2);
    return it->second;
  };
  for (const Triangle& t : m.triangles) {
    const std::uint32_t ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]),
                        ca = midpoint(t[2], t[0]);
    out.triangles.push_back({t[0], ab, ca});
    out.triangles.push_back({ab, t[1], bc});
    out.triangles.push_back({ca, bc, t[2]});
    out.triangles.push_back({ab, bc, ca});
  }
  return out;
}

TEST(Subdivide, LoopCubeBetweenInscribedSphereAndCube) {
  // Loop approximates: on the bare 12-triangle cube (corners of valence 3
  // to 6) its limit shrinks below the inscribed sphere. A cube whose faces
  // are first split flat (48 triangles a face) keeps its flat faces and
  // rounds its edges and corners.
  const double side = 10;
  const Mesh cube = split_flat(split_flat(split_flat(cube_mesh({side, side, side}, true))));
  ASSERT_NEAR(volume(cube), side * side * side, 1e-9);
  const Mesh s = subdivide(cube, {.iterations = 3});
  expect_closed_solid(s);
  const double v = volume(s);
  EXPECT_GT(v, 4.0 / 3 * kPi * std::pow(side / 2, 3));  // 523.6
  EXPECT_LT(v, side * side * side);
  // Loop approximates (shrinks): the result lies inside the cube.
  const Box b = bounds(s);
  for (int i = 0; i < 3; ++i) {
    EXPECT_GE(b.min[i], -side / 2);
    EXPECT_LE(b.max[i], side / 2);
  }
  // Convex-ish: no vertex further than 0.5% of the side outside the plane
  // of any face (Loop with irregular valences is not exactly convex near
  // the rounded edges), checked on every 16th face.
  double outside = 0;
  for (std::size_t f = 0; f < s.triangles.size(); f += 16) {
    const Triangle& t = s.triangles[f];
    const Vec3 a = s.vertices[t[0]];
    const Vec3 n = cross(s.vertices[t[1]] - a, s.vertices[t[2]] - a);
    const Vec3 u = n / norm(n);
    for (const Vec3& p : s.vertices) outside = std::max(outside, dot(u, p - a));
  }
  EXPECT_LT(outside, 0.005 * side);
  EXPECT_NO_THROW(check_printable(s, Precision::Float));
}

TEST(Subdivide, CatmullClarkRunsOnThePolygonForm) {
  // A cube's polygon form is 6 quads: one step gives 24 quads (48
  // triangles), two give 96 quads — not the 36 quads a triangle soup gives.
  const Mesh cube = cube_mesh({10, 10, 10}, true);
  const Mesh one = subdivide(cube, {.method = Subdivision::CatmullClark, .iterations = 1});
  EXPECT_EQ(one.triangles.size(), 48u);
  EXPECT_EQ(one.vertices.size(), 26u);  // 8 corners + 12 edges + 6 faces
  const Mesh two = subdivide(cube, {.method = Subdivision::CatmullClark, .iterations = 2});
  EXPECT_EQ(two.triangles.size(), 192u);
  expect_closed_solid(two);
  // On so coarse a control mesh (the cube's six quads) the surface shrinks
  // to less than the inscribed sphere, as Loop's does on the bare cube.
  EXPECT_GT(volume(two), 0.3 * 1000);
  EXPECT_LT(volume(two), 4.0 / 3 * kPi * 125);
  // Symmetric: the centroid stays at the origin.
  const Box b = bounds(two);
  EXPECT_TRUE(test::near(b.min, -1 * b.max, 1e-12));
}

TEST(Subdivide, KeepsOrientationOfMirroredInput) {
  // A mesh whose vertices and triangles come in an unusual order still
  // comes back outward (volume > 0), and iterations = 0 returns it as is.
  const Mesh m = transformed(sphere_mesh(3, 12), Mat4::scaling({-1, 1, 1}));
  ASSERT_GT(volume(m), 0);
  const Mesh same = subdivide(m, {.iterations = 0});
  EXPECT_EQ(same.vertices, m.vertices);
  EXPECT_EQ(same.triangles, m.triangles);
  for (Subdivision method : {Subdivision::Loop, Subdivision::Sqrt3, Subdivision::CatmullClark}) {
    expect_closed_solid(subdivide(m, {.method = method, .iterations = 2}));
  }
}

TEST(Subdivide, RefusesOpenMeshesAndBadOptions) {
  Mesh open = cube_mesh({1, 1, 1}, false);
  open.triangles.pop_back();
  try {
    subdivide(open, {});
    ADD_FAILURE() << "an open mesh was subdivided";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Geometry);
    EXPECT_NE(std::string(e.what()).find("closed 2-manifold"), std::string::npos) << e.what();
  }
  EXPECT_THROW(subdivide(cube_mesh({1, 1, 1}, false), {.iterations = 9}), Error);
  EXPECT_THROW(subdivide(cube_mesh({1, 1, 1}, false), {.iterations = -1}), Error);
}

// ---- decimation -------------------------------------------------------------------

TEST(Decimate, DenseSphereTo2000Faces) {
  const double r = 10;
  const Mesh dense = sphere_mesh(r, 317);
  ASSERT_GT(dense.triangles.size(), 100'000u);
  const Mesh d = decimate(dense, {.faces = 2000});
  EXPECT_LE(d.triangles.size(), 2000u);
  EXPECT_GE(d.triangles.size(), 1990u);
  expect_closed_solid(d);
  EXPECT_NO_THROW(check_printable(d, Precision::Double));
  const double h = hausdorff(dense, d);
  EXPECT_LT(h, 0.01 * r) << "Hausdorff distance " << h;
  EXPECT_GT(h, 0);  // it did change
  // And it is still a sphere: every vertex within 1% of the radius.
  for (const Vec3& v : d.vertices) EXPECT_NEAR(norm(v), r, 0.01 * r);
}

TEST(Decimate, RatioAndErrorBound) {
  const Mesh m = sphere_mesh(5, 64);
  const std::size_t n = m.triangles.size();
  const Mesh half = decimate(m, {.ratio = 0.5});
  EXPECT_LE(half.triangles.size(), n / 2 + 1);
  EXPECT_GE(half.triangles.size(), n / 2 - 2);
  expect_closed_solid(half);
  // A tight error bound stops the collapses long before the target.
  const Mesh tight = decimate(m, {.faces = 100, .max_error = 1e-4});
  EXPECT_GT(tight.triangles.size(), n / 2);
  expect_closed_solid(tight);
  EXPECT_LT(hausdorff(m, tight), 1e-3);
}

TEST(Decimate, KeepsFlatFacesFlat) {
  // The polygon caps of a cylinder are dense fans: decimating keeps them
  // planar and the solid's volume.
  const Mesh c = cylinder_mesh(10, 5, 5, 200, false);
  const Mesh d = decimate(c, {.ratio = 0.25});
  expect_closed_solid(d);
  for (const Vec3& v : d.vertices) {
    EXPECT_TRUE(std::fabs(v.z) < 1e-9 || std::fabs(v.z - 10) < 1e-9) << to_string(v);
  }
}

TEST(Decimate, ConversionToOpenMeshIsExact) {
  // A collapse keeps one of its two vertices where it is, so after a few
  // collapses every vertex must still be bit-identical to an input vertex
  // (the conversions to and from OpenMesh change no coordinate), and the
  // result is still outward (they keep the corner order).
  const Mesh m = transformed(sphere_mesh(3, 40), Mat4::translation({0.1, 1.0 / 3, -2}));
  const Mesh d = decimate(m, {.faces = m.triangles.size() - 40});
  EXPECT_EQ(d.triangles.size(), m.triangles.size() - 40);
  std::vector<Vec3> input = m.vertices;
  auto less = [](Vec3 a, Vec3 b) { return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z); };
  std::sort(input.begin(), input.end(), less);
  for (const Vec3& v : d.vertices) {
    EXPECT_TRUE(std::binary_search(input.begin(), input.end(), v, less)) << to_string(v);
  }
  expect_closed_solid(d);
  EXPECT_NEAR(volume(d), volume(m), 0.01 * volume(m));
}

TEST(Decimate, RejectsBadOptions) {
  const Mesh m = sphere_mesh(1, 16);
  EXPECT_THROW(decimate(m, {}), Error);                              // neither
  EXPECT_THROW(decimate(m, {.faces = 10, .ratio = 0.5}), Error);     // both
  EXPECT_THROW(decimate(m, {.ratio = 1.5}), Error);                  // out of range
  EXPECT_THROW(decimate(m, {.faces = 2}), Error);                    // below a tetrahedron
  EXPECT_THROW(decimate(m, {.faces = 10, .max_error = -1}), Error);  // negative bound
  const Mesh same = decimate(m, {.faces = 100000});
  EXPECT_EQ(same.triangles, m.triangles);
}

// ---- smoothing --------------------------------------------------------------------

TEST(Smooth, TaubinSmoothsNoiseAndKeepsVolume) {
  const double r = 10;
  Mesh m = sphere_mesh(r, 64);
  test::Random random;
  for (Vec3& v : m.vertices) v = v * (1 + random.uniform(-0.02, 0.02));
  auto roughness = [&](const Mesh& s) {  // RMS deviation from the mean radius
    double mean = 0, sq = 0;
    for (const Vec3& v : s.vertices) mean += norm(v);
    mean /= static_cast<double>(s.vertices.size());
    for (const Vec3& v : s.vertices) sq += (norm(v) - mean) * (norm(v) - mean);
    return std::sqrt(sq / static_cast<double>(s.vertices.size()));
  };
  const Mesh s = smooth(m, {.iterations = 10});
  expect_closed_solid(s);
  EXPECT_EQ(s.triangles, m.triangles);
  EXPECT_LT(roughness(s), roughness(m) / 2);
  EXPECT_NEAR(volume(s), volume(m), 1e-9 * volume(m));
  // Without the volume step Taubin still shrinks little, plain Laplacian a lot.
  const Mesh free = smooth(m, {.iterations = 10, .keep_volume = false});
  EXPECT_NEAR(volume(free), volume(m), 0.02 * volume(m));
}

TEST(Smooth, RejectsBadOptions) {
  const Mesh m = cube_mesh({1, 1, 1}, false);
  EXPECT_THROW(smooth(m, {.iterations = -1}), Error);
  EXPECT_THROW(smooth(m, {.lambda = 0.5, .mu = 0.1}), Error);
  EXPECT_EQ(smooth(m, {.iterations = 0}).vertices, m.vertices);
}

// Shape's mesh-operation methods: a new solid from the placed shape, a fresh
// record, the same colour and name.
TEST(Subdivide, ShapeMethodKeepsColourAndName) {
  const Shape s =
      Shape::cube({2, 2, 2}, true).translated({5, 0, 0}).with_color({1, 0, 0, 1}).with_name("lid");
  const Shape t = s.subdivided({.iterations = 1});
  EXPECT_EQ(t.name(), "lid");
  EXPECT_EQ(t.color(), s.color());
  EXPECT_TRUE(t.transform().is_identity());
  const Mesh m = to_mesh(t);
  EXPECT_EQ(m.triangles.size(), 48u);
  const Box b = bounds(m);
  EXPECT_NEAR((b.min.x + b.max.x) / 2, 5, 1e-12);  // subdivided where it was placed
  EXPECT_EQ(t.kind().rfind("Loop subdivision of (cube 2×2×2 centered @ t=(5, 0, 0)", 0), 0u)
      << t.kind();
  EXPECT_EQ(s.decimated({.faces = 12}).name(), "lid");
  EXPECT_EQ(s.smoothed({}).color(), s.color());
  EXPECT_THROW(Shape::circle(1).smoothed({}), Error);  // 2D: no solid to smooth
}

TEST(Repair, ShapeMethodReportsWhatChanged) {
  RepairReport report;
  report.flipped_faces = 7;
  const Shape fixed = Shape::cube({1, 1, 1}).with_name("box").repaired({}, &report);
  EXPECT_FALSE(report.changed());
  EXPECT_EQ(fixed.name(), "box");
  EXPECT_EQ(volume(to_mesh(fixed)), 1);
  try {
    Shape::cube({1, 1, 1}).repaired({.max_hole_edges = 2});
    ADD_FAILURE() << "accepted";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "repair: max_hole_edges must be at least 3, got 2");
  }
}

// ---- repair -----------------------------------------------------------------------

const fs::path kRepair = fs::path(VERSOR_TEST_DATA) / "repair";

std::vector<fs::path> files_in(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.is_regular_file() && format_from_extension(e.path())) files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// The report field a corpus file's name prefix says must be non-zero.
std::size_t named_change(const std::string& name, const RepairReport& r) {
  if (name.starts_with("flipped_")) return r.flipped_faces;
  if (name.starts_with("duplicate_")) return r.duplicate_faces;
  if (name.starts_with("hole_")) return r.holes_filled;
  if (name.starts_with("unwelded_")) return r.welded_vertices;
  if (name.starts_with("degenerate_")) return r.degenerate_faces;
  if (name.starts_with("cavity_")) return r.flipped_faces;
  if (name.starts_with("mixed_")) return r.flipped_faces * r.holes_filled * r.duplicate_faces;
  ADD_FAILURE() << name << ": no expectation for this prefix";
  return 0;
}

TEST(Repair, CorpusBecomesPrintable) {
  const auto files = files_in(kRepair);
  ASSERT_GE(files.size(), 10u);
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.filename().string());
    const Mesh broken = read_mesh_file(file);
    EXPECT_FALSE(check_manifold(broken).ok() && volume(broken) > 0 && broken.triangles.size() == 12)
        << "not broken";
    const Repaired r = repair(broken);
    EXPECT_NO_THROW(check_printable(r.mesh, Precision::Double));
    EXPECT_NO_THROW(check_printable(round_for_export(r.mesh, Precision::Float), Precision::Float));
    EXPECT_TRUE(r.report.changed());
    EXPECT_GT(named_change(file.filename().string(), r.report), 0u) << r.report.describe();
    // Already repaired: nothing more to do.
    EXPECT_FALSE(repair(r.mesh).report.changed()) << repair(r.mesh).report.describe();
  }
}

TEST(Repair, ReportsExactlyWhatChanged) {
  auto report_of = [](const std::string& name) { return repair(read_mesh_file(kRepair / name)); };
  const Repaired one = report_of("flipped_one.off");
  EXPECT_EQ(one.report.flipped_faces, 1u);
  EXPECT_EQ(one.report.describe(), "1 triangle flipped");
  EXPECT_NEAR(volume(one.mesh), 1000, 1e-9);

  EXPECT_EQ(report_of("flipped_five.obj").report.flipped_faces, 5u);
  EXPECT_EQ(report_of("flipped_inside_out.off").report.flipped_faces, 12u);

  const Repaired same = report_of("duplicate_same.off");
  EXPECT_EQ(same.report.duplicate_faces, 2u);
  EXPECT_EQ(same.mesh.triangles.size(), 12u);

  // A coincident opposite pair goes entirely; the hole it leaves is filled.
  const Repaired opposite = report_of("duplicate_opposite.off");
  EXPECT_EQ(opposite.report.duplicate_faces, 2u);
  EXPECT_EQ(opposite.report.holes_filled, 1u);
  EXPECT_EQ(opposite.report.fill_triangles, 1u);
  EXPECT_NEAR(volume(opposite.mesh), 1000, 1e-9);

  const Repaired square = report_of("hole_square.obj");
  EXPECT_EQ(square.report.holes_filled, 1u);
  EXPECT_EQ(square.report.fill_triangles, 2u);
  EXPECT_NEAR(volume(square.mesh), 1000, 1e-9);

  const Repaired octagon = report_of("hole_octagon.off");
  EXPECT_EQ(octagon.report.holes_filled, 1u);
  EXPECT_EQ(octagon.report.fill_triangles, 6u);
  EXPECT_NEAR(volume(octagon.mesh), 0.5 * 8 * 25 * std::sin(2 * kPi / 8) * 10, 1e-9);

  const Repaired soup = report_of("unwelded_soup.obj");
  EXPECT_EQ(soup.report.welded_vertices, 36u - 8u);
  EXPECT_EQ(soup.mesh.vertices.size(), 8u);

  const Repaired facets = report_of("unwelded_facets.stl");
  EXPECT_EQ(facets.mesh.vertices.size(), 8u);
  EXPECT_NEAR(volume(facets.mesh), 1000, 1e-3);

  const Repaired repeated = report_of("degenerate_repeated.stl");
  EXPECT_EQ(repeated.report.degenerate_faces, 2u);

  const Repaired cap = report_of("degenerate_cap.off");
  EXPECT_EQ(cap.report.degenerate_faces, 1u);
  EXPECT_EQ(cap.mesh.triangles.size(), 14u);  // the far side split at the cap's corner
  EXPECT_NEAR(volume(cap.mesh), 1000, 1e-9);

  // The cavity faces inward: the solid is the shell.
  const Repaired cavity = report_of("cavity_outward.off");
  EXPECT_EQ(cavity.report.flipped_faces, 12u);
  EXPECT_NEAR(volume(cavity.mesh), 1000 - 64, 1e-9);

  const Repaired fine = repair(cube_mesh({1, 2, 3}, false));
  EXPECT_FALSE(fine.report.changed());
  EXPECT_EQ(fine.report.describe(), "no changes");
  EXPECT_EQ(fine.mesh.vertices, cube_mesh({1, 2, 3}, false).vertices);
}

TEST(Repair, ManyCapsAndALargeCleanMesh) {
  // A cube of 8×8 squares a face; every top triangle along the top's four
  // edges is split at the middle of its edge on the cube's edge, and a
  // zero-area triangle closes the side face there (dyadic coordinates, so
  // the middles are exactly on their edges). All caps go, the side
  // triangles are split instead.
  const Mesh cube = split_flat(split_flat(split_flat(cube_mesh({10, 10, 10}, true))));
  Mesh capped = cube;
  auto on_top_edge = [](Vec3 p, Vec3 q) {
    return p.z == 5 && q.z == 5 &&
           ((std::fabs(p.x) == 5 && p.x == q.x) || (std::fabs(p.y) == 5 && p.y == q.y));
  };
  std::size_t caps = 0;
  for (std::size_t f = 0, count = capped.triangles.size(); f < count; ++f) {
    const Triangle t = capped.triangles[f];
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = t[k], b = t[(k + 1) % 3], c = t[(k + 2) % 3];
      const Vec3 pa = capped.vertices[a], pb = capped.vertices[b], pc = capped.vertices[c];
      if (pc.z == 5 && on_top_edge(pa, pb)) {
        const auto mid = static_cast<std::uint32_t>(capped.vertices.size());
        capped.vertices.push_back((pa + pb) / 2);
        capped.triangles[f] = {a, mid, c};
        capped.triangles.push_back({mid, b, c});
        capped.triangles.push_back({b, mid, a});  // the cap, against the split side
        ++caps;
        break;
      }
    }
  }
  ASSERT_GE(caps, 4u * 7u);  // 8 a cube edge, less where a corner triangle has two
  ASSERT_TRUE(check_manifold(capped).ok());
  const Repaired r = repair(capped);
  EXPECT_EQ(r.report.degenerate_faces, caps);
  EXPECT_NO_THROW(check_printable(r.mesh, Precision::Double));
  EXPECT_EQ(r.mesh.triangles.size(), cube.triangles.size() + 2 * caps);
  EXPECT_NEAR(volume(r.mesh), 1000, 1e-9);

  // A clean 100k-triangle mesh comes back as it was.
  const Mesh big = sphere_mesh(10, 317);
  const Repaired same = repair(big);
  EXPECT_FALSE(same.report.changed()) << same.report.describe();
  EXPECT_EQ(same.mesh.vertices, big.vertices);
  EXPECT_EQ(same.mesh.triangles, big.triangles);
}

TEST(Repair, BeyondRepairIsAClearError) {
  const auto files = files_in(kRepair / "beyond");
  ASSERT_GE(files.size(), 3u);
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.filename().string());
    try {
      repair(read_mesh_file(file));
      ADD_FAILURE() << "repaired a mesh beyond repair";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::Geometry);
      EXPECT_NE(std::string(e.what()).find("beyond repair"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace versor
