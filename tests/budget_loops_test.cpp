// The time limit inside the kernel's remaining long loops (issue 16, items 2
// and 3): polygon triangulation and what stands on it (polygon{}, the
// extrusions, sweeps, large polyhedron faces), polyhedron{} validation, the
// mesh readers, the comparison `versor test` makes with a reference, and the
// CGAL engine's count of what a boolean places before it places it. A
// budget whose deadline has passed must stop each with the budget's own
// message; under no limit they give what they always gave. No test here
// times anything: bench/limits.sh measures how soon they stop.
#include <versor/error.h>
#include <versor/geometry.h>
#include <versor/io.h>
#include <versor/regress.h>
#include <versor/shape.h>
#include <versor/sweep.h>

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "cli.h"
#include "support.h"

namespace versor {
namespace {

using test::contains;
using test::Outcome;
using test::run_source;
using test::spheres;

const Budget& late() {
  static const Budget b = Budget::seconds_from_now(-1, "late");
  return b;
}

// Whether `run` stops with the late budget's Error(Limit).
template <class Run>
::testing::AssertionResult stops(const Run& run) {
  try {
    run();
  } catch (const Error& e) {
    if (e.code() == ErrorCode::Limit && std::string(e.what()) == "late")
      return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "stopped by another error: " << e.what();
  }
  return ::testing::AssertionFailure() << "not stopped";
}

// n points on a circle, counter-clockwise (or clockwise, for a hole).
std::vector<Vec2> ring(Vec2 c, double r, int n, bool hole) {
  std::vector<Vec2> out;
  for (int i = 0; i < n; ++i) {
    const double a = (hole ? -2 : 2) * std::numbers::pi * i / n;
    out.push_back({c.x + r * std::cos(a), c.y + r * std::sin(a)});
  }
  return out;
}

// A disc of n points with four holes of n / 8 points each.
Polygon2 holed(int n) {
  Polygon2 p;
  p.rings.push_back(ring({0, 0}, 10, n, false));
  for (const Vec2 c : {Vec2{4, 4}, Vec2{-4, 4}, Vec2{-4, -4}, Vec2{4, -4}})
    p.rings.push_back(ring(c, 2, n / 8, true));
  return p;
}

// ---- triangulation and what uses it -----------------------------------------

TEST(BudgetLoops, TriangulationStopsOnAPassedDeadline) {
  const Polygon2 p = holed(4000);
  EXPECT_TRUE(stops([&] { triangulate(p, late()); }));
  EXPECT_TRUE(stops([&] { normalized(p, late()); }));
  EXPECT_TRUE(stops([&] { Shape::polygon(p, late()); }));
  EXPECT_TRUE(stops([&] { linear_extrude(p, {}, late()); }));
  Polygon2 right = p;  // in x > 0, for a revolve
  for (auto& r : right.rings)
    for (Vec2& v : r) v.x += 20;
  EXPECT_TRUE(stops([&] { rotate_extrude(right, {}, late()); }));
  EXPECT_TRUE(stops([&] { sweep(p, {{0, 0, 0}, {0, 0, 5}, {1, 0, 10}}, {}, late()); }));
  // A small outline triangulates at once, but a thousand slices are built
  // layer by layer.
  LinearExtrude many;
  many.slices = 1000;
  many.twist = 90;
  EXPECT_TRUE(stops([&] { linear_extrude(holed(64), many, late()); }));

  // Under no limit: n + 2h - 2 triangles (h holes), covering the region.
  const std::vector<Triangle> t = triangulate(p);
  EXPECT_EQ(t.size(), point_count(p) + 2 * 4 - 2);
  std::vector<Vec2> at;
  for (const auto& r : p.rings) at.insert(at.end(), r.begin(), r.end());
  double covered = 0;
  for (const Triangle& k : t) covered += cross(at[k[1]] - at[k[0]], at[k[2]] - at[k[0]]) / 2;
  EXPECT_NEAR(covered, area(p), 1e-9 * area(p));
  EXPECT_NEAR(volume(linear_extrude(p, {})), area(p), 1e-9 * area(p));
}

TEST(BudgetLoops, AnExtrusionStopsAtTheTimeLimitThroughTheCli) {
  // One line, a few Lua instructions: the hook never runs, the time goes
  // into triangulating the 100,000-gon (which the watchdog of the `versor`
  // program would end; lua::main here arms none).
  test::TempDir dir;
  const Outcome r = run_source(dir, "extrude.lua",
                               "return circle{r = 10, fn = 100000}:linear_extrude{height = 1}\n",
                               {"--max-seconds", "0.000001"});
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(
      contains(r.err, "extrude.lua:1: time limit of 1e-06 s reached (raise it with --max-seconds)"))
      << r.err;
}

// ---- polyhedron{} ---------------------------------------------------------------

TEST(BudgetLoops, PolyhedronStopsOnAPassedDeadline) {
  // A prism over a 20,000-gon: two large faces (each one triangulation) and
  // 20,000 side quads.
  const int n = 20000;
  std::vector<Vec3> points;
  std::vector<std::vector<std::uint32_t>> faces(2);
  for (int i = 0; i < n; ++i) {
    const double a = 2 * std::numbers::pi * i / n;
    points.push_back({std::cos(a), std::sin(a), 0});
    points.push_back({std::cos(a), std::sin(a), 1});
  }
  for (int i = n - 1; i >= 0; --i) faces[0].push_back(static_cast<std::uint32_t>(2 * i));
  for (int i = 0; i < n; ++i) faces[1].push_back(static_cast<std::uint32_t>(2 * i + 1));
  for (int i = 0; i < n; ++i) {
    const auto a = static_cast<std::uint32_t>(2 * i),
               b = static_cast<std::uint32_t>(2 * ((i + 1) % n));
    faces.push_back({a, b, b + 1, a + 1});
  }
  EXPECT_TRUE(stops([&] { polyhedron_mesh(points, faces, late()); }));
  EXPECT_TRUE(stops([&] { Shape::polyhedron(points, faces, late()); }));
  // Many small faces: the validation loops check it too.
  const Mesh s = sphere_mesh(1, 128);
  std::vector<std::vector<std::uint32_t>> triangles;
  for (const Triangle& t : s.triangles) triangles.push_back({t[0], t[1], t[2]});
  EXPECT_TRUE(stops([&] { polyhedron_mesh(s.vertices, triangles, late()); }));
  // Under no limit: the prism, 2 (n - 2) + 2 n triangles, its volume the
  // n-gon's area.
  const Mesh m = polyhedron_mesh(points, faces);
  EXPECT_EQ(m.triangles.size(), static_cast<std::size_t>(4 * n - 4));
  const double gon = n / 2.0 * std::sin(2 * std::numbers::pi / n);
  EXPECT_NEAR(volume(m), gon, 1e-9);
  EXPECT_EQ(polyhedron_mesh(s.vertices, triangles).triangles.size(), s.triangles.size());
}

// ---- readers --------------------------------------------------------------------

TEST(BudgetLoops, ReadersStopOnAPassedDeadline) {
  const Mesh m = sphere_mesh(1, 128);  // thousands of triangles
  ReadLimits stopped;
  stopped.budget = late();
  std::ostringstream binary, ascii, off, obj, three;
  write_stl_binary(binary, m);
  write_stl_ascii(ascii, m);
  write_off(off, m);
  write_obj(obj, m);
  write_3mf(three, {Part{"sphere", std::nullopt, m}});
  auto read = [](const std::string& text, auto reader, const ReadLimits& limits) {
    std::istringstream in(text);
    return reader(in, "part", limits);
  };
  const auto stl = [](std::istream& in, const std::string& name, const ReadLimits& l) {
    return read_stl(in, name, l);
  };
  const auto off_reader = [](std::istream& in, const std::string& name, const ReadLimits& l) {
    return read_off(in, name, l);
  };
  const auto obj_reader = [](std::istream& in, const std::string& name, const ReadLimits& l) {
    return read_obj(in, name, l);
  };
  const auto three_reader = [](std::istream& in, const std::string& name, const ReadLimits& l) {
    return read_3mf(in, name, l).front().mesh;
  };
  EXPECT_TRUE(stops([&] { read(binary.str(), stl, stopped); }));
  EXPECT_TRUE(stops([&] { read(ascii.str(), stl, stopped); }));
  EXPECT_TRUE(stops([&] { read(off.str(), off_reader, stopped); }));
  EXPECT_TRUE(stops([&] { read(obj.str(), obj_reader, stopped); }));
  EXPECT_TRUE(stops([&] { read(three.str(), three_reader, stopped); }));
  // One face of 20,000 corners (a disc) is one triangulation.
  std::ostringstream text;
  text.precision(17);
  text << "OFF\n20000 1 0\n";
  for (int i = 0; i < 20000; ++i) {
    const double a = 2 * std::numbers::pi * i / 20000;
    text << std::cos(a) << ' ' << std::sin(a) << " 0\n";
  }
  text << 20000;
  for (int i = 0; i < 20000; ++i) text << ' ' << i;
  const std::string disc = text.str() + "\n";
  EXPECT_TRUE(stops([&] { read(disc, off_reader, stopped); }));
  // By path, as import() reads.
  test::TempDir dir;
  test::write_file(dir / "part.stl", binary.str());
  EXPECT_TRUE(stops([&] { read_mesh_file(dir / "part.stl", stopped); }));
  // Under no limit every reader gives the whole mesh.
  for (const Mesh& got : {read(binary.str(), stl, {}), read(ascii.str(), stl, {}),
                          read(off.str(), off_reader, {}), read(obj.str(), obj_reader, {}),
                          read(three.str(), three_reader, {}), read_mesh_file(dir / "part.stl")}) {
    EXPECT_EQ(got.triangles.size(), m.triangles.size());
    EXPECT_NEAR(volume(got), volume(m), 1e-5);
  }
  EXPECT_EQ(read(disc, off_reader, {}).triangles.size(), 19998u);
}

TEST(BudgetLoops, AnImportStopsAtTheTimeLimitThroughTheCli) {
  test::TempDir dir;
  std::ostringstream big;
  write_stl_binary(big, sphere_mesh(1, 256));  // 65,000 triangles
  test::write_file(dir / "big.stl", big.str());
  const Outcome r =
      run_source(dir, "import.lua", "return import('big.stl')\n", {"--max-seconds", "0.000001"});
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(
      contains(r.err, "import.lua:1: time limit of 1e-06 s reached (raise it with --max-seconds)"))
      << r.err;
  // repair_import reads the same way.
  const Outcome repaired = run_source(dir, "repair.lua", "return repair_import('big.stl')\n",
                                      {"--max-seconds", "0.000001"});
  EXPECT_EQ(repaired.status, 1);
  EXPECT_TRUE(contains(repaired.err, "repair.lua:1: time limit of 1e-06 s reached"))
      << repaired.err;
}

// ---- versor test: the comparison with the reference ------------------------------

TEST(BudgetLoops, TheComparisonWithAReferenceStopsOnAPassedDeadline) {
  // `versor test` compares a script's result with its reference within the
  // script's budget: the sampled distance queries check it.
  const Mesh reference = sphere_mesh(1, 64);
  Mesh actual = reference;
  for (Vec3& v : actual.vertices) v = v * 1.001;
  EXPECT_TRUE(stops([&] { compare(reference, actual, {}, late()); }));
  EXPECT_TRUE(stops([&] { hausdorff_distance(reference, actual, late()); }));
  // Under no limit: about the 0.001 the vertices moved (a face's centroid
  // moved 0.001 times its distance from the centre).
  EXPECT_NEAR(hausdorff_distance(reference, actual).value, 0.001, 2e-6);
  EXPECT_FALSE(compare(reference, actual).ok());
}

// ---- the CGAL engine counts what a boolean places --------------------------------

TEST(BudgetLoops, TheCgalEngineRefusesAUnionTooBigToPlaceBeforeItStarts) {
  // The 200,000 spheres, by CGAL's corefinement: refused with the
  // plane engine's message, before any copy is made.
  test::TempDir dir;
  const Outcome r =
      run_source(dir, "spheres.lua", spheres(200000, "return union(t)\n"), {"--engine", "cgal"});
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.err,
                       "spheres.lua:5: geometry memory limit of 3072 MiB reached: placing "
                       "the 200000 solids of the union of 200000 needs 18741 MiB (raise it with "
                       "--max-geometry)"))
      << r.err;
  // 40 spheres place about 3.7 MiB: over a limit of 2 MiB, under one of 5,
  // where the union is what it is (40 disjoint spheres).
  const std::string forty = spheres(40, "print(union(t):volume())\nreturn cube(1)\n");
  const Outcome small =
      run_source(dir, "small.lua", forty, {"--engine", "cgal", "--max-geometry", "2"});
  EXPECT_EQ(small.status, 1);
  EXPECT_TRUE(contains(small.err,
                       "small.lua:5: geometry memory limit of 2 MiB reached: placing "
                       "the 40 solids of the union of 40 needs 3.7"))
      << small.err;
  const Outcome few =
      run_source(dir, "few.lua", forty, {"--engine", "cgal", "--max-geometry", "5"});
  ASSERT_EQ(few.status, 0) << few.err;
  EXPECT_NEAR(std::stod(few.out), 40 * volume(sphere_mesh(1, 64)), 1e-6);
  // A mirrored primitive is a placed copy too (under a matrix node).
  const Outcome mirrored =
      run_source(dir, "mirrored.lua",
                 spheres(40, "for i = 1, 40 do t[i] = t[i]:mirror{1, 0, 0} end\nreturn union(t)\n"),
                 {"--engine", "cgal", "--max-geometry", "2"});
  EXPECT_EQ(mirrored.status, 1);
  EXPECT_TRUE(contains(mirrored.err, "placing the 40 solids of the union of 40 needs 3.7"))
      << mirrored.err;
}

}  // namespace
}  // namespace versor
