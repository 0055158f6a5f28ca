// The regression comparator (regress.h): each measure against meshes whose
// differences are known by construction.
#include <versor/error.h>
#include <versor/geometry.h>
#include <versor/io.h>
#include <versor/regress.h>

#include <cmath>
#include <sstream>
#include <string>

#include "support.h"

namespace versor {
namespace {

const Check& find(const Comparison& c, const std::string& measure) {
  for (const Check& k : c.checks)
    if (k.measure == measure) return k;
  throw std::runtime_error("no check " + measure);
}

Mesh shifted(Mesh m, Vec3 d) {
  for (Vec3& v : m.vertices) v = v + d;
  return m;
}

TEST(Regress, IdenticalMeshesPassEveryMeasure) {
  const Mesh m = sphere_mesh(7, 24);
  const Comparison c = compare(m, m);
  EXPECT_TRUE(c.ok()) << c.describe_failures();
  ASSERT_EQ(c.checks.size(), 7u);
  for (const Check& k : c.checks) EXPECT_EQ(k.amount, 0) << k.measure;
  EXPECT_EQ(c.describe_failures(), "");
}

TEST(Regress, MeasuresOfACube) {
  const MeshMeasures m = measure(cube_mesh({2, 3, 4}, false));
  EXPECT_DOUBLE_EQ(m.volume, 24);
  EXPECT_DOUBLE_EQ(m.area, 52);
  EXPECT_EQ(m.bounds.max, (Vec3{2, 3, 4}));
  EXPECT_EQ(m.triangles, 12u);
  EXPECT_TRUE(m.manifold);
  EXPECT_EQ(m.genus, 0);
}

// An OFF reference reads back to the very doubles written, so a fresh run of
// the same script compares as identical.
TEST(Regress, OffReferenceReadsBackExactly) {
  const Mesh m = torus_mesh(20, 3.3, 37, 11);  // coordinates from sines: all 17 digits matter
  std::stringstream s;
  write_off(s, m);
  const Mesh back = read_off(s, "reference.off");
  EXPECT_EQ(back.vertices, m.vertices);
  EXPECT_EQ(back.triangles, m.triangles);
  EXPECT_EQ(find(compare(back, m), "hausdorff").amount, 0);
}

// A translation by d puts every point of one cube at distance d (at most) from
// the other, and a vertex exactly at d: the sampled distance is d.
TEST(Regress, ShiftWithinAndBeyondTheHausdorffTolerance) {
  const Mesh cube = cube_mesh({10, 10, 10}, false);
  Tolerance t;
  t.hausdorff = 0.1;
  t.bounds = 1;  // isolate the distance
  t.volume = t.area = 1;

  const Comparison near = compare(cube, shifted(cube, {0.05, 0, 0}), t);
  EXPECT_TRUE(near.ok()) << near.describe_failures();
  EXPECT_NEAR(find(near, "hausdorff").amount, 0.05, 1e-12);

  const Comparison far = compare(cube, shifted(cube, {0, 0.2, 0}), t);
  EXPECT_FALSE(far.ok());
  const Check& h = find(far, "hausdorff");
  EXPECT_FALSE(h.pass);
  EXPECT_NEAR(h.amount, 0.2, 1e-12);
  EXPECT_EQ(h.limit, 0.1);
  EXPECT_EQ(far.describe_failures().rfind("hausdorff distance 0.2 near ", 0), 0u)
      << far.describe_failures();

  // Under the default tolerances (1e-6) a shift of 5e-7 passes, 2e-6 fails,
  // on the bounds as well as on the distance.
  EXPECT_TRUE(compare(cube, shifted(cube, {0, 0, 5e-7})).ok());
  const Comparison tiny = compare(cube, shifted(cube, {0, 0, 2e-6}));
  EXPECT_FALSE(find(tiny, "hausdorff").pass);
  EXPECT_FALSE(find(tiny, "bounds").pass);
  EXPECT_TRUE(find(tiny, "volume").pass);
}

// One corner pulled out along the diagonal by s: the farthest point is that
// corner, at s·√3 from the original cube (the nearest point is the corner
// it left). Exact, since vertices are always sampled.
TEST(Regress, HausdorffIsExactAtAMovedVertex) {
  const Mesh cube = cube_mesh({10, 10, 10}, false);
  Mesh bumped = cube;
  std::size_t corner = 0;
  for (std::size_t i = 0; i < bumped.vertices.size(); ++i)
    if (bumped.vertices[i] == Vec3{10, 10, 10}) corner = i;
  bumped.vertices[corner] = {10.25, 10.25, 10.25};
  const Distance d = hausdorff_distance(cube, bumped);
  EXPECT_NEAR(d.value, 0.25 * std::sqrt(3.0), 1e-12);
  EXPECT_EQ(d.where, (Vec3{10.25, 10.25, 10.25}));
  EXPECT_NEAR(hausdorff_distance(bumped, cube).value, d.value, 1e-12);  // symmetric
}

TEST(Regress, VolumeChangeBeyondToleranceIsReportedWithTheAmount) {
  const Mesh ref = cube_mesh({10, 10, 10}, false);
  const Comparison c = compare(ref, cube_mesh({10, 10, 10.1}, false));
  const Check& v = find(c, "volume");
  EXPECT_FALSE(v.pass);
  EXPECT_NEAR(v.amount, 0.01, 1e-12);  // 1010 / 1000 - 1
  EXPECT_EQ(v.limit, 1e-6);
  EXPECT_EQ(v.detail, "1010 vs reference 1000 (+1 %, tolerance 1e-06 relative)");
  EXPECT_NE(c.describe_failures().find("volume 1010 vs reference 1000 (+1 %"), std::string::npos);

  // Within a script's looser tolerance it passes.
  Tolerance loose;
  loose.volume = 0.02;
  EXPECT_TRUE(find(compare(ref, cube_mesh({10, 10, 10.1}, false), loose), "volume").pass);
}

TEST(Regress, GenusChangeFails) {
  const Mesh ring = torus_mesh(10, 3, 32, 12);
  const Comparison c = compare(cylinder_mesh(6, 13, 13, 32, false), ring);
  const Check& g = find(c, "genus");
  EXPECT_FALSE(g.pass);
  EXPECT_EQ(g.amount, 1);
  EXPECT_EQ(g.detail, "1 vs reference 0");
}

TEST(Regress, OpenMeshIsNotLikeAClosedReference) {
  const Mesh cube = cube_mesh({1, 1, 1}, false);
  Mesh open = cube;
  open.triangles.pop_back();
  const Comparison c = compare(cube, open);
  EXPECT_FALSE(find(c, "manifold").pass);
  EXPECT_EQ(find(c, "manifold").detail, "not a closed 2-manifold vs reference closed 2-manifold");
  EXPECT_EQ(find(c, "genus").detail, "none (not a closed 2-manifold) vs reference 0");
}

// The same cube with its top face split at its center: 14 triangles instead
// of 12, every other measure equal.
TEST(Regress, TriangleBand) {
  const Mesh ref = cube_mesh({10, 10, 10}, false);
  Mesh split = ref;
  for (std::size_t f = 0; f < split.triangles.size(); ++f) {
    const Triangle t = split.triangles[f];
    bool top = true;
    for (auto i : t) top = top && split.vertices[i].z == 10;
    if (!top) continue;
    split.triangles.erase(split.triangles.begin() + static_cast<std::ptrdiff_t>(f));
    const auto c = static_cast<std::uint32_t>(split.vertices.size());
    split.vertices.push_back({5, 5, 10});
    for (int k = 0; k < 3; ++k) split.triangles.push_back({t[k], t[(k + 1) % 3], c});
    break;
  }
  ASSERT_EQ(split.triangles.size(), 14u);

  const Comparison c = compare(ref, split);  // default band ±5 %: ±0.6 triangles
  EXPECT_EQ(c.describe_failures(), "triangles 14 vs reference 12 (+2, band ±0.6 = 5 %)");
  EXPECT_EQ(find(c, "triangles").amount, 2);
  EXPECT_LT(find(c, "hausdorff").amount, 1e-12);

  Tolerance wide;
  wide.triangles = 0.2;  // ±2.4
  EXPECT_TRUE(compare(ref, split, wide).ok());
}

TEST(Regress, EmptyMeshes) {
  const Mesh empty;
  EXPECT_TRUE(compare(empty, empty).ok());
  const Comparison c = compare(cube_mesh({1, 1, 1}, false), empty);
  EXPECT_FALSE(find(c, "hausdorff").pass);
  EXPECT_TRUE(std::isinf(find(c, "hausdorff").amount));
}

TEST(Regress, ToleranceMustBeFiniteAndNotNegative) {
  EXPECT_NO_THROW(validate(Tolerance{}));
  Tolerance t;
  t.hausdorff = -0.5;
  try {
    validate(t);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "tolerance hausdorff must be a finite number >= 0, got -0.5");
  }
  t.hausdorff = 0;
  t.volume = std::nan("");
  EXPECT_THROW(validate(t), Error);
}

// The measured value is printed exactly, so a near miss is visible.
TEST(Regress, ExpectationMessages) {
  EXPECT_EQ(expect_near("volume", 1000, 1000, 0), "");
  EXPECT_EQ(expect_near("volume", 1000.00001, 1000, default_tolerance(1000)),
            "volume 1000.00001, expected 1000 ± 1e-06");
  EXPECT_EQ(default_tolerance(0.5), 1e-9);
  const Mesh cube = cube_mesh({1, 2, 3}, false);
  EXPECT_EQ(expect_bounds(bounds(cube), {0, 0, 0}, {1, 2, 3}, 0), "");
  EXPECT_EQ(expect_bounds(bounds(cube), {0, 0, 0}, {1, 2, 3.5}, 0.1),
            "bounds (0, 0, 0) to (1, 2, 3), expected (0, 0, 0) to (1, 2, 3.5) ± 0.1");
  EXPECT_EQ(expect_bounds(Box{}, {0, 0, 0}, {0, 0, 0}, 1),
            "bounds empty, expected (0, 0, 0) to (0, 0, 0) ± 1");
  Mesh open = cube;
  open.triangles.pop_back();
  EXPECT_EQ(expect_manifold(cube), "");
  EXPECT_EQ(expect_manifold(open).rfind("manifold, but the mesh is not a closed 2-manifold: 3 "
                                        "boundary edges (the mesh is open)",
                                        0),
            0u);
  EXPECT_EQ(expect_genus(measure(cube), 1), "genus 0, expected 1");
  EXPECT_EQ(expect_genus(measure(open), 0), "genus 0, but the mesh is not a closed 2-manifold");
  EXPECT_EQ(expect_triangles(12, 12, 12), "");
  EXPECT_EQ(expect_triangles(12, 13, 13), "triangles 12, expected 13");
  EXPECT_EQ(expect_triangles(12, 1, 10), "triangles 12, expected 1 to 10");
}

}  // namespace
}  // namespace versor
