// The export contract (round_for_export, check_printable) and export_parts:
// shapes to files, by extension, rounded to the format's precision, checked
// before a byte is written, under the triangle limit and the budget.
#include <versor/error.h>
#include <versor/export.h>
#include <versor/geometry.h>
#include <versor/io.h>
#include <versor/shape.h>

#include <cmath>
#include <string>
#include <vector>

#include "support.h"

namespace versor {
namespace {

namespace fs = std::filesystem;

// The Error export_parts throws ("" and no error: "written").
std::string export_error(const fs::path& path, const std::vector<NamedShape>& shapes,
                         const ExportOptions& o = {}, ErrorCode code = ErrorCode::InvalidArgument) {
  try {
    export_parts(path, shapes, o);
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), code) << e.what();
    return e.what();
  }
  return "written";
}

TEST(Export, RefusesMeshesThatAreNotPrintable) {
  test::TempDir dir;
  const fs::path out = dir / "a.stl";
  test::write_file(out, "earlier");
  auto message = [&](const Mesh& m) {
    try {
      export_stl(out, m);
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::Geometry);
      return std::string(e.what());
    }
    return std::string("written");
  };
  Mesh open = cube_mesh({1, 1, 1}, false);
  open.triangles.pop_back();
  EXPECT_EQ(message(open).rfind("mesh is not a closed solid: 3 boundary edges", 0), 0u);

  Mesh inside_out = cube_mesh({1, 1, 1}, false);
  for (Triangle& t : inside_out.triangles) std::swap(t[1], t[2]);
  EXPECT_EQ(message(inside_out), "mesh is inside out (its faces wind inward)");

  // Two vertices 1e-12 apart are distinct doubles but the same float.
  Mesh close = linear_extrude(
      Polygon2{{{{0, 0}, {1, 0}, {1, 0.5}, {1, 0.5 + 1e-12}, {1, 1}, {0, 1}}}}, {1, false});
  // check_printable alone refuses it; export_stl welds the pair first
  // (round_for_export) and then writes a valid mesh.
  try {
    check_printable(close, Precision::Float);
    ADD_FAILURE() << "accepted";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "rounding to float merges vertices 2 and 3 at (1, 0.5, 0)");
  }
  RoundingRepair repair;
  const Mesh welded = round_for_export(close, Precision::Float, &repair);
  EXPECT_EQ(repair.welded, 2u);   // one on each cap
  EXPECT_EQ(repair.dropped, 4u);  // the wall quad between them, and a cap triangle on each end
  EXPECT_NO_THROW(check_printable(welded, Precision::Float));
  Mesh huge = cube_mesh({1, 1, 1}, false);
  huge.vertices[7] = {1e39, 1, 1};
  EXPECT_EQ(message(huge).rfind("vertex 7 at (1e+39, 1, 1) is beyond the range of a float", 0), 0u)
      << message(huge);

  EXPECT_EQ(message(Mesh{}), "nothing to write: the mesh has no triangles");
  EXPECT_EQ(test::read_file(out), "earlier");  // never touched

  EXPECT_EQ(message(cube_mesh({1, 1, 1}, false)), "written");
  EXPECT_EQ(test::read_file(out).size(), 84u + 12u * 50u);
}

TEST(Export, PartsGoByExtensionAtTheFormatsPrecision) {
  test::TempDir dir;
  // A turned cube: coordinates no float holds.
  const Shape turned = Shape::cube({1, 1, 1}).rotated(Quat::from_axis_angle({0, 0, 1}, 30));
  const Exported stl = export_parts(dir / "a.stl", {{"", turned}}, {});
  EXPECT_EQ(stl.triangles, 12u);
  EXPECT_EQ(stl.summary.rfind("12 triangles, volume 1, bounds ", 0), 0u) << stl.summary;
  for (const Vec3& v : read_mesh_file(dir / "a.stl").vertices)
    EXPECT_EQ(v, round_to_float(v));  // floats
  export_parts(dir / "a.off", {{"", turned}}, {});
  const Mesh off = read_mesh_file(dir / "a.off");
  EXPECT_TRUE(std::any_of(off.vertices.begin(), off.vertices.end(),
                          [](Vec3 v) { return v != round_to_float(v); }));  // doubles, exactly
  ExportOptions ascii;
  ascii.ascii_stl = true;
  export_parts(dir / "t.stl", {{"", turned}}, ascii);
  EXPECT_EQ(test::read_file(dir / "t.stl").rfind("solid versor", 0), 0u);

  // Several named, coloured parts: 3MF objects; one after another in OFF
  // (COFF, as a part has a colour) and in OBJ (with its MTL).
  const std::vector<NamedShape> parts = {
      {"lid", Shape::cube({1, 1, 1}).with_color({1, 0, 0, 1})},
      {"", Shape::sphere(1, {.fn = 8}).translated({3, 0, 0}).with_name("ball")}};
  const Exported three = export_parts(dir / "m.3mf", parts, {});
  EXPECT_EQ(three.summary.rfind("2 parts, ", 0), 0u) << three.summary;
  const std::vector<Part> back = read_3mf(dir / "m.3mf");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].name, "lid");
  EXPECT_EQ(back[1].name, "ball");  // the shape's own name
  EXPECT_TRUE(back[0].color.has_value());
  EXPECT_EQ(read_mesh_file(dir / "m.3mf").triangles.size(), three.triangles);  // merged
  export_parts(dir / "m.off", parts, {});
  EXPECT_EQ(test::read_file(dir / "m.off").rfind("COFF", 0), 0u);
  EXPECT_EQ(read_mesh_file(dir / "m.off").triangles.size(), three.triangles);
  export_parts(dir / "m.obj", parts, {});
  EXPECT_TRUE(fs::exists(dir / "m.mtl"));
}

TEST(Export, RefusalsComeBeforeAnyByteIsWritten) {
  test::TempDir dir;
  const Shape c = Shape::cube({1, 1, 1});
  EXPECT_EQ(export_error(dir / "a.step", {{"", c}}),
            "unsupported format '.step' for " + (dir / "a.step").string() +
                " (use .stl, .off, .obj, .3mf or .png, .svg or .dxf for 2D)");
  EXPECT_EQ(export_error(dir / "a.stl", {}), "nothing to write to " + (dir / "a.stl").string());
  EXPECT_EQ(export_error(dir / "a.stl", {{"", c}, {"", c}}),
            (dir / "a.stl").string() +
                " holds one solid; write several shapes to .3mf, or to separate files");
  EXPECT_EQ(export_error(dir / "a.stl", {{"", Shape::circle(1)}}),
            "circle r=1 fn=5 is 2D; extrude it to get a solid");

  ExportOptions limited;
  limited.triangle_limit = 20;
  limited.triangles_before = 12;
  limited.limit_hint = "raise it with --max-triangles";
  EXPECT_EQ(export_error(dir / "b.stl", {{"", c}}, limited, ErrorCode::Limit),
            "triangle limit of 20 reached: " + (dir / "b.stl").string() +
                " would bring the output to 24 triangles (raise it with --max-triangles)");
  limited.budget = Budget::seconds_from_now(-1, "out of time");
  limited.triangle_limit = 0;
  EXPECT_EQ(export_error(dir / "c.stl",
                         {{"", Shape::boolean(BoolOp::Union, {c, c.translated({0.5, 0, 0})})}},
                         limited, ErrorCode::Limit),
            "out of time");
  EXPECT_TRUE(fs::is_empty(dir.path()));
}

TEST(Export, AFailureNamesTheLineThatMadeTheShape) {
  // Two interpenetrating tetrahedra: closed, but crossing themselves.
  std::vector<Vec3> p;
  for (double o : {0.0, 0.5})
    for (Vec3 v : {Vec3{0, 0, 0}, Vec3{2, 0, 0}, Vec3{0, 2, 0}, Vec3{0, 0, 2}})
      p.push_back(v + Vec3{o, 0, 0});
  const Shape bad =
      Shape::polyhedron(
          p,
          {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}, {4, 6, 5}, {4, 5, 7}, {5, 6, 7}, {4, 7, 6}})
          .with_site("bad.lua:9");
  test::TempDir dir;
  try {
    export_parts(dir / "x.stl", {{"", bad}}, {});
    ADD_FAILURE() << "written";
  } catch (const Error& e) {
    EXPECT_EQ(e.site(), "bad.lua:9");
    EXPECT_NE(std::string(e.what()).find("intersects itself"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace versor
