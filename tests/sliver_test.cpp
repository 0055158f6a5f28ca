// No sliver is exported (issue 16, item 4): the normal a reader computes
// from a file's float corners (normal_error, as admesh does), the repair
// that round_for_export makes of needles and caps rounding leaves, pieces
// rounding flattens dropped ("nothing to write"), and a union touching at a
// point refused the same way by is_manifold() and by export, in both engines.
#include <gtest/gtest.h>

#include <versor/error.h>
#include <versor/geometry.h>
#include <versor/io.h>
#include <versor/matrix.h>
#include <versor/mesh.h>
#include <versor/printable.h>
#include <versor/quaternion.h>

#include <cmath>
#include <string>
#include <vector>

#include "cli.h"
#include "geometry/validate.h"
#include "support.h"

namespace versor {
namespace {

Vec3 f(double x, double y, double z) {
  return round_to_float(Vec3{x, y, z});
}

TEST(Slivers, NormalErrorIsWhatAReaderComputesInFloat) {
  // Well-shaped triangles: exact, or off by a few float roundings.
  EXPECT_EQ(normal_error({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, Precision::Float), 0);
  EXPECT_LT(normal_error(f(0.3, 1.7, 2.9), f(4.1, -0.6, 3.3), f(-1.2, 2.2, 7.7), Precision::Float),
            1e-6);
  // Flat (three corners on a line): no normal at all.
  EXPECT_EQ(normal_error({0, 0, 0}, {1, 1, 1}, {2, 2, 2}, Precision::Float), 1);
  EXPECT_EQ(normal_error({0, 0, 0}, {1, 1, 1}, {2, 2, 2}, Precision::Double), 1);
  // A well-shaped triangle 1e-7 across: admesh's normal vanishes (its
  // cross product is under 1e-12), so in float it is ill-defined; in double
  // nothing vanishes.
  EXPECT_EQ(normal_error({0, 0, 0}, {1e-7, 0, 0}, {0, 1e-7, 0}, Precision::Float), 1);
  EXPECT_LT(normal_error({0, 0, 0}, {1e-7, 0, 0}, {0, 1e-7, 0}, Precision::Double), 1e-12);
  // A cap: the third corner a few units in the last place off the segment
  // between the others. The float differences (5.2 - 1.1 is not exact in
  // float) carry errors as large as the cap's height, so the normal a reader
  // computes is far off; in double the same corners are fine.
  const Vec3 a = f(1.1, 2.3, 3.7), b = f(9.3, 5.1, 7.7);
  int caps = 0;
  for (int k = 1; k <= 8; ++k) {
    const Vec3 mid = 0.5 * (a + b);
    const Vec3 c = f(mid.x, mid.y, mid.z + k * 4.8e-7);  // k units in the last place of 6
    if (cross(b - a, c - a) == Vec3{}) continue;
    const double e = normal_error(a, b, c, Precision::Float);
    EXPECT_GT(e, 1e-3) << k;  // admesh "fixes" it
    EXPECT_LT(normal_error(a, b, c, Precision::Double), 1e-6) << k;
    ++caps;
  }
  EXPECT_GE(caps, 6);
  // A cap is bad from every corner.
  const Vec3 cap = f(5.2, 3.7, 5.7 + 9.6e-7);
  EXPECT_GT(normal_error(a, b, cap, Precision::Float), 1e-3);
  EXPECT_GT(normal_error(b, cap, a, Precision::Float), 1e-3);
  EXPECT_GT(normal_error(cap, a, b, Precision::Float), 1e-3);
  // A needle (tip a, its far end 1e-4 wide) is bad from its tip only, the
  // differences from the tip being long and almost parallel.
  int bad_tips = 0;
  for (int k = 1; k <= 8; ++k) {
    const Vec3 c = f(b.x + k * 1.3e-5, b.y - k * 1.1e-5, b.z + k * 0.7e-5);
    if (normal_error(a, b, c, Precision::Float) >= kNormalTolerance) ++bad_tips;
    EXPECT_LT(normal_error(b, c, a, Precision::Float), 1e-5) << k;
    EXPECT_LT(normal_error(c, a, b, Precision::Float), 1e-5) << k;
  }
  EXPECT_GE(bad_tips, 4);
}

// A unit cube turned about (1, 2, 3) by `degrees` whose first triangle is
// split 1-to-3 at a point `height` inside its first edge: a cap that far
// high on that edge. A closed solid, exact in double.
Mesh capped_cube(double height, double degrees) {
  Mesh m = cube_mesh({1, 1, 1}, false);
  const Triangle t = m.triangles.front();
  const Vec3 a = m.vertices[t[0]], b = m.vertices[t[1]], c = m.vertices[t[2]];
  const Vec3 mid = 0.5 * (a + b);
  const Vec3 toward = c - mid;
  const auto p = static_cast<std::uint32_t>(m.vertices.size());
  m.vertices.push_back(mid + (height / norm(toward)) * toward);
  m.triangles.front() = {t[0], t[1], p};  // the cap
  m.triangles.push_back({t[1], t[2], p});
  m.triangles.push_back({t[2], t[0], p});
  const Quat q = Quat::from_axis_angle({1, 2, 3}, degrees);
  for (Vec3& v : m.vertices) v = q.rotate(v) + Vec3{0.25, 0.5, 0.75};
  return m;
}

TEST(Slivers, RoundingRepairsCapsAndKeepsTheSolidClosed) {
  int ill = 0, cases = 0;
  for (const double height : {1e-9, 1e-8, 3e-8, 1e-7, 2e-7}) {
    for (const double degrees : {17.0, 31.0, 53.0, 71.0}) {
      const Mesh m = capped_cube(height, degrees);
      ASSERT_TRUE(check_manifold(m).ok());
      ASSERT_NEAR(volume(m), 1, 1e-12);
      // The cap is well-defined in double...
      EXPECT_TRUE(ill_defined_normals(m, Precision::Double).triangles.empty());
      // ...and, rounded to float, often not.
      Mesh rounded = m;
      for (Vec3& v : rounded.vertices) v = round_to_float(v);
      if (!ill_defined_normals(rounded, Precision::Float).triangles.empty()) ++ill;
      ++cases;
      // The export rounding removes it: closed, the same volume, every
      // normal well-defined, accepted by the contract.
      RoundingRepair repair;
      const Mesh out = round_for_export(m, Precision::Float, &repair);
      EXPECT_TRUE(check_manifold(out).two_manifold()) << height << " " << degrees;
      EXPECT_NEAR(volume(out), 1, 1e-6) << height << " " << degrees;
      EXPECT_TRUE(ill_defined_normals(out, Precision::Float).triangles.empty())
          << height << " " << degrees;
      EXPECT_NO_THROW(check_printable(out, Precision::Float, repair)) << height << " " << degrees;
      EXPECT_LE(out.triangles.size(), 14u);
    }
  }
  EXPECT_EQ(cases, 20);
  EXPECT_GE(ill, 10);  // the repair had work to do
}

// A unit cube with a flat fin on its top edge y = 0, z = 1: the square
// (0, 0, 1) (1, 0, 1) (1, -1, 1) (0, -1, 1) twice, in opposite orientations
// and split along different diagonals. That is what rounding makes of a
// seam between two faces a hair apart: the fin's two sheets share the
// cube's edge, which four triangles then use, and bound nothing. Lifted by
// `lift` at (1, -1), the fin bounds a volume.
Mesh cube_with_fin(double lift) {
  Mesh m = cube_mesh({1, 1, 1}, false);
  auto vertex = [&](Vec3 p) {
    for (std::uint32_t v = 0; v < m.vertices.size(); ++v)
      if (m.vertices[v] == p) return v;
    m.vertices.push_back(p);
    return static_cast<std::uint32_t>(m.vertices.size() - 1);
  };
  const std::uint32_t a = vertex({0, 0, 1}), b = vertex({1, 0, 1}), e = vertex({1, -1, 1 + lift}),
                      f = vertex({0, -1, 1});
  m.triangles.push_back({a, e, b});  // one sheet, facing +z
  m.triangles.push_back({a, f, e});
  m.triangles.push_back({b, e, f});  // the other, facing -z, split the other way
  m.triangles.push_back({b, f, a});
  return m;
}

TEST(Slivers, ASeamRoundingWeldedShutIsRemoved) {
  const Mesh m = cube_with_fin(0);
  const ManifoldReport before = check_manifold(m);
  EXPECT_GT(before.overused_edges, 0u);
  EXPECT_EQ(before.boundary_edges, 0u);
  for (const Precision precision : {Precision::Float, Precision::Double}) {
    RoundingRepair repair;
    const Mesh out = round_for_export(m, precision, &repair);
    EXPECT_EQ(repair.seams, 4u);
    EXPECT_EQ(repair.dropped, 4u);
    EXPECT_EQ(out.triangles.size(), 12u);
    EXPECT_TRUE(check_manifold(out).two_manifold());
    EXPECT_NEAR(volume(out), 1, 1e-12);
    EXPECT_EQ(genus(out), 0);
    EXPECT_NO_THROW(check_printable(out, precision, repair));
  }
  // is_manifold() says what export does: the file holds the cube.
  EXPECT_TRUE(check_manifold_as_written(m).two_manifold());

  // A fin that bounds a volume is no seam: kept, and refused.
  const Mesh thick = cube_with_fin(0.01);
  RoundingRepair repair;
  const Mesh out = round_for_export(thick, Precision::Float, &repair);
  EXPECT_EQ(repair.seams, 0u);
  EXPECT_EQ(out.triangles.size(), 16u);
  EXPECT_FALSE(check_manifold_as_written(thick).two_manifold());
  try {
    check_printable(out, Precision::Float, repair);
    ADD_FAILURE() << "accepted";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("mesh is not a closed solid: ", 0), 0u) << e.what();
  }
  // One sheet alone is open: kept, and refused too.
  Mesh open = cube_with_fin(0);
  open.triangles.resize(14);
  EXPECT_EQ(round_for_export(open, Precision::Float).triangles.size(), 14u);
  EXPECT_FALSE(check_manifold_as_written(open).two_manifold());
  // A valid mesh is left as it is.
  const Mesh cube = cube_mesh({1, 1, 1}, false);
  RoundingRepair none;
  EXPECT_EQ(round_for_export(cube, Precision::Float, &none).triangles, cube.triangles);
  EXPECT_EQ(none.dropped, 0u);
}

TEST(Slivers, ThePinchedVertexIsNotManifold) {
  // Two unit cubes sharing one corner vertex (index 6 of the first, (1, 1, 1)).
  Mesh m = cube_mesh({1, 1, 1}, false);
  Mesh other = transformed(m, Mat4::translation({1, 1, 1}));
  append(m, other);
  std::uint32_t corner = 0, twin = 0;
  for (std::uint32_t v = 0; v < 8; ++v)
    if (m.vertices[v] == Vec3{1, 1, 1}) corner = v;
  for (std::uint32_t v = 8; v < 16; ++v)
    if (m.vertices[v] == Vec3{1, 1, 1}) twin = v;
  for (Triangle& t : m.triangles)
    for (std::uint32_t& v : t)
      if (v == twin) v = corner;
  drop_unused_vertices(m);
  const ManifoldReport r = check_manifold(m);
  EXPECT_EQ(r.boundary_edges + r.overused_edges + r.bad_indices, 0u);
  EXPECT_EQ(r.pinched_vertices, 1u);
  EXPECT_TRUE(r.ok());  // booleans take it
  EXPECT_FALSE(r.two_manifold());
  EXPECT_FALSE(check_manifold_as_written(m).two_manifold());
  EXPECT_EQ(r.sample, (Vec3{1, 1, 1}));
  EXPECT_EQ(r.describe(),
            "1 vertices where the surface touches itself at a point only; first near "
            "(1, 1, 1)");
  try {
    check_printable(m, Precision::Float);
    ADD_FAILURE() << "accepted";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("mesh is not a closed solid: 1 vertices where", 0), 0u)
        << e.what();
  }
  // The two cubes apart are fine, and so is a sphere (one fan per vertex).
  EXPECT_TRUE(check_manifold(cube_mesh({1, 1, 1}, false)).two_manifold());
}

// Removing caps stops on the budget: with its deadline passed, CGAL's
// collapse and flip step throws the limit before it changes anything, and
// so does the export rounding that calls it.
TEST(Slivers, TheCapRepairStopsOnTheBudget) {
  const Budget late = Budget::seconds_from_now(-1, "time limit of 1 s reached");
  for (const double height : {1e-9, 1e-8}) {
    const Mesh m = capped_cube(height, 17);
    Mesh rounded = m;
    for (Vec3& v : rounded.vertices) v = round_to_float(v);
    const IllDefinedNormals ill = ill_defined_normals(rounded, Precision::Float);
    ASSERT_FALSE(ill.triangles.empty()) << height;
    const Mesh kept = rounded;
    try {
      remove_almost_degenerate_faces(rounded, 1e-4, ill.triangles, late);
      ADD_FAILURE() << "not stopped";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::Limit);
      EXPECT_STREQ(e.what(), "time limit of 1 s reached");
    }
    EXPECT_EQ(rounded.triangles, kept.triangles);
    try {
      round_for_export(m, Precision::Float, nullptr, late);
      ADD_FAILURE() << "not stopped";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::Limit);
    }
    // With time, the same step removes the cap.
    Mesh repaired = kept;
    EXPECT_TRUE(remove_almost_degenerate_faces(repaired, 1e-4, ill.triangles, Budget{}));
    EXPECT_NE(repaired.triangles, kept.triangles);
    EXPECT_LT(ill_defined_normals(repaired, Precision::Float).triangles.size(),
              ill.triangles.size());
    EXPECT_TRUE(check_manifold(repaired).two_manifold());
  }
}

using test::Outcome;

Outcome run(const test::TempDir& dir, const std::string& source, std::vector<std::string> args) {
  const std::string path = (dir / "model.lua").string();
  test::write_file(path, source);
  args.insert(args.begin(), path);
  return test::versor_cmd(args);
}

// The cube turned by a hair minus itself is a wedge 1.7e-10 thick: in
// float nothing is left of it ("nothing to write", never "zero-area
// triangles after rounding"). In double, a valid file, or, where the engine's
// mesh has vertices that coincide in double (any writer welds them), a
// refusal that is_manifold() announces.
TEST(Slivers, AWedgeThinnerThanAFloatIsNothingToWrite) {
  test::TempDir dir;
  const std::string script = R"(
local a = cube(10):rotate(1e-9, {0, 0, 1})
local d = a - cube(10)
print(d:is_manifold())
return d
)";
  int written = 0;
  for (const char* engine : {"plane", "cgal"}) {
    const Outcome stl = run(dir, script, {"-o", (dir / "w.stl").string(), "--engine", engine});
    EXPECT_EQ(stl.status, 1) << engine << stl.err;
    EXPECT_NE(stl.err.find("model.lua:3: nothing to write: rounded to float, the solid is thinner "
                           "than its precision and nothing of it is left"),
              std::string::npos)
        << engine << stl.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "w.stl"));
    const Outcome off = run(dir, script, {"-o", (dir / "w.off").string(), "--engine", engine});
    if (off.status == 0) {
      ++written;
      EXPECT_EQ(off.out.substr(0, 5), "true\n") << engine;
      const Mesh back = read_mesh_file(dir / "w.off");
      const double theta = 1e-9 * std::acos(-1.0) / 180;
      EXPECT_NEAR(volume(back), 1000 * theta, 1e-3 * 1000 * theta) << engine;
      EXPECT_TRUE(check_manifold(back).ok()) << engine;
    } else {
      EXPECT_EQ(off.status, 1) << engine;
      EXPECT_EQ(off.out.substr(0, 6), "false\n") << engine;
      EXPECT_NE(off.err.find("model.lua:3: mesh is not a closed solid: "), std::string::npos)
          << engine << off.err;
    }
    std::filesystem::remove(dir / "w.off");
  }
  EXPECT_GE(written, 1);  // CGAL's
}

// Cubes touching at one corner: is_manifold() says false and export refuses,
// in both engines; touching along an edge, the union itself is refused.
TEST(Slivers, AUnionTouchingAtAPointIsRefusedLikeIsManifoldSays) {
  test::TempDir dir;
  for (const char* engine : {"plane", "cgal"}) {
    const Outcome corner = run(dir, R"(
local u = cube(1) + cube(1):translate(1, 1, 1)
print(u:is_manifold(), u:volume())
return u
)",
                               {"-o", (dir / "c.stl").string(), "--engine", engine});
    EXPECT_EQ(corner.status, 1) << engine << corner.err;
    EXPECT_EQ(corner.out, "false\t2.0\n") << engine;
    EXPECT_NE(corner.err.find("model.lua:2: mesh is not a closed solid: 1 vertices where the "
                              "surface touches itself at a point only; first near (1, 1, 1)"),
              std::string::npos)
        << engine << corner.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "c.stl"));
    const Outcome edge = run(dir, "return cube(1) + cube(1):translate(1, 1, 0)",
                             {"-o", (dir / "e.stl").string(), "--engine", engine});
    EXPECT_EQ(edge.status, 1) << engine;
    EXPECT_NE(edge.err.find("has no valid result: it would not be a closed 2-manifold"),
              std::string::npos)
        << engine << edge.err;
  }
}

// The prism and the cone of tests/slivers/hexagon_cone_parts.lua, turned
// apart and the cone moved onto the prism's turned top in doubles: the exact
// union keeps a seam of slivers between the two hexagons, which rounding to
// float welds shut. The STL export removes it (both engines): the file holds
// the closed solid of genus 0 and the expected volume. In double the plane
// engine's seam is kept (a valid solid of genus 1); CGAL's mesh in double
// has the seam's corners a unit in the last place apart, where its edges
// are shared wrongly: that edge is collapsed and the seam removed. Either
// way is_manifold() says true, and the OFF is written.
TEST(Slivers, TheWeldedSeamOfTurnedPartsIsRemovedOnExport) {
  test::TempDir dir;
  std::string script =
      test::read_file(std::string(VERSOR_SOURCE_DIR) + "/tests/slivers/hexagon_cone_parts.lua");
  const std::size_t end = script.rfind("return s");
  ASSERT_NE(end, std::string::npos);
  script.replace(end, 8, "print(s:is_manifold())\nreturn s");
  const double hexagon = 3 * std::sqrt(3.0) / 2 * 25, expected = hexagon * 10 * 4 / 3;
  for (const char* engine : {"plane", "cgal"}) {
    for (const char* name : {"h.stl", "h.off"}) {
      const Outcome o = run(dir, script, {"-o", (dir / name).string(), "--engine", engine});
      ASSERT_EQ(o.status, 0) << engine << " " << name << o.err;
      EXPECT_EQ(o.out.substr(0, 5), "true\n") << engine << " " << name;
      const Mesh back = read_mesh_file(dir / name);
      EXPECT_TRUE(check_manifold(back).two_manifold()) << engine << " " << name;
      EXPECT_NEAR(volume(back), expected, 1e-6 * expected) << engine << " " << name;
      if (std::string(name) == "h.stl") {
        EXPECT_EQ(genus(back), 0) << engine;
        EXPECT_TRUE(ill_defined_normals(back, Precision::Float).triangles.empty()) << engine;
        // 22, and in the plane engine's two caps where the cone's base
        // edges pass a prism top corner the seam had cut (each with one
        // more side triangle; their normals are well-defined).
        EXPECT_LE(back.triangles.size(), 26u) << engine;
      } else {
        // The plane engine's seam is real in double; CGAL's is gone.
        EXPECT_EQ(genus(back), std::string(engine) == "plane" ? 1 : 0) << engine;
      }
    }
  }
}

}  // namespace
}  // namespace versor
