// Mesh file formats: the OFF and OBJ writers, the STL, OFF and OBJ readers,
// and the corpus of files in tests/data (broken/, good/, parses_but_open/,
// written by tests/fuzz/make_corpus.py).
#include <versor/error.h>
#include <versor/geometry.h>
#include <versor/io.h>
#include <versor/mesh.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <locale>
#include <map>
#include <sstream>

#include "support.h"

namespace versor {
namespace {

namespace fs = std::filesystem;

const fs::path kData = VERSOR_TEST_DATA;

std::string written(void (*write)(std::ostream&, const Mesh&), const Mesh& m) {
  std::ostringstream out;
  write(out, m);
  return out.str();
}

Mesh read_text(MeshFormat format, const std::string& text, const ReadLimits& limits = {}) {
  std::istringstream in(text);
  const std::string name = format == MeshFormat::Stl   ? "t.stl"
                           : format == MeshFormat::Off ? "t.off"
                                                       : "t.obj";
  switch (format) {
    case MeshFormat::Stl:
      return read_stl(in, name, limits);
    case MeshFormat::Off:
      return read_off(in, name, limits);
    case MeshFormat::Obj:
    case MeshFormat::ThreeMf:  // not text: parts_test.cpp
      break;
  }
  return read_obj(in, name, limits);
}

// The message of the error reading `text` throws ("" if it reads), checking
// the error's code.
std::string error_of(MeshFormat format, const std::string& text, ErrorCode code = ErrorCode::Format,
                     const ReadLimits& limits = {}) {
  try {
    read_text(format, text, limits);
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), code) << e.what();
    return e.what();
  }
  return "";
}

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

// Same vertices, bit for bit (so -0 differs from 0), and the same triangles.
::testing::AssertionResult identical(const Mesh& a, const Mesh& b) {
  if (a.vertices.size() != b.vertices.size() || a.triangles != b.triangles) {
    return ::testing::AssertionFailure() << a.vertices.size() << " vs " << b.vertices.size()
                                         << " vertices, or different triangles";
  }
  for (std::size_t i = 0; i < a.vertices.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      if (!same_bits(a.vertices[i][k], b.vertices[i][k])) {
        return ::testing::AssertionFailure() << "vertex " << i << " coordinate " << k << ": "
                                             << a.vertices[i][k] << " vs " << b.vertices[i][k];
      }
    }
  }
  return ::testing::AssertionSuccess();
}

// `read` has the triangles of `original` with every corner rounded to float,
// bit for bit, and one vertex per original vertex (their floats are distinct).
::testing::AssertionResult float_identical(const Mesh& original, const Mesh& read) {
  if (read.triangles.size() != original.triangles.size() ||
      read.vertices.size() != original.vertices.size()) {
    return ::testing::AssertionFailure()
           << read.triangles.size() << " triangles and " << read.vertices.size()
           << " vertices read, " << original.triangles.size() << " and " << original.vertices.size()
           << " written";
  }
  for (std::size_t t = 0; t < read.triangles.size(); ++t) {
    for (int c = 0; c < 3; ++c) {
      const Vec3 want = original.vertices[original.triangles[t][c]];
      const Vec3 got = read.vertices[read.triangles[t][c]];
      for (int k = 0; k < 3; ++k) {
        if (!same_bits(static_cast<float>(want[k]), got[k])) {
          return ::testing::AssertionFailure() << "triangle " << t << " corner " << c << ": "
                                               << to_string(got) << " vs " << to_string(want);
        }
      }
    }
  }
  return ::testing::AssertionSuccess();
}

// A prism over a regular polygon of n sides inscribed in the circle of radius r.
Mesh prism(double r, int n, double height) {
  LinearExtrude options;
  options.height = height;
  return linear_extrude(circle_polygon(r, n), options);
}

const std::vector<Triangle> kTetraTriangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};

// Doubles that print badly: not short in decimal, tiny, subnormal, -0, huge.
Mesh awkward_mesh() {
  return {{{0.1, 1.0 / 3, 1e-300},
           {-0.0, 1e300, -2.0 / 3},
           {4.9406564584124654e-324, -1.7976931348623157e308, 123456789.123456789},
           {-1e-5, 2.5, -0.0}},
          kTetraTriangles};
}

// The same for floats (an STL stores floats): subnormal, -0, near FLT_MAX.
Mesh awkward_float_mesh() {
  return {{{0.1, 1.0 / 3, 1e-30},
           {-0.0, 3e38, -2.0 / 3},
           {1.4e-45, -3.4e38, 123456.789},
           {-1e-5, 2.5, 7}},
          kTetraTriangles};
}

std::vector<Mesh> sample_meshes() {
  return {cube_mesh({1, 2, 3}, false), prism(3, 40, 2), awkward_mesh()};
}

// A numpunct that would turn 0.5 into "0,5" and 1000 into "1.000" if a writer
// used the stream's number formatting.
struct CommaDecimals : std::numpunct<char> {
  char do_decimal_point() const override { return ','; }
  char do_thousands_sep() const override { return '.'; }
  std::string do_grouping() const override { return "\3"; }
};

// The L-shaped prism: the L (0,0) (2,0) (2,1) (1,1) (1,2) (0,2) has area 3,
// the prism height 1, so volume 3 and surface 2·3 + perimeter 8 = 14.
const std::vector<Vec3> kLPrism = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0},
                                   {1, 2, 0}, {0, 2, 0}, {0, 0, 1}, {2, 0, 1},
                                   {2, 1, 1}, {1, 1, 1}, {1, 2, 1}, {0, 2, 1}};
// Caps start at the corner (2, 1): a fan from the first corner would leave the L.
const std::vector<std::vector<int>> kLPrismFaces = {
    {2, 1, 0, 5, 4, 3}, {8, 9, 10, 11, 6, 7}, {0, 1, 7, 6},   {1, 2, 8, 7},
    {2, 3, 9, 8},       {3, 4, 10, 9},        {4, 5, 11, 10}, {5, 0, 6, 11}};

// ---- writers ---------------------------------------------------------------------

TEST(Formats, OffTextIsPrintfExactAndLocaleFree) {
  // Expected digits from Python's '%.17g' % v (C printf), not from the writer.
  const Mesh m{{{0.1, 1.0 / 3, 1e-300}, {-0.0, 2, 1e300}, {0.5, -1.5, 123456789012345678.0}},
               {{0, 1, 2}, {2, 1, 0}}};
  std::ostringstream out;
  out.imbue(std::locale(std::locale::classic(), new CommaDecimals));
  write_off(out, m);
  EXPECT_EQ(out.str(),
            "OFF\n"
            "3 2 0\n"
            "0.10000000000000001 0.33333333333333331 1e-300\n"
            "-0 2 1.0000000000000001e+300\n"
            "0.5 -1.5 1.2345678901234568e+17\n"
            "3 0 1 2\n"
            "3 2 1 0\n");
}

TEST(Formats, ObjTextIsPrintfExactAndOneBased) {
  const Mesh m{{{0.1, 1.0 / 3, 1e-300}, {-0.0, 2, 1e300}, {0.5, -1.5, 123456789012345678.0}},
               {{0, 1, 2}, {2, 1, 0}}};
  std::ostringstream out;
  out.imbue(std::locale(std::locale::classic(), new CommaDecimals));
  write_obj(out, m);
  EXPECT_EQ(out.str(),
            "v 0.10000000000000001 0.33333333333333331 1e-300\n"
            "v -0 2 1.0000000000000001e+300\n"
            "v 0.5 -1.5 1.2345678901234568e+17\n"
            "f 1 2 3\n"
            "f 3 2 1\n");
}

TEST(Formats, WritersAreDeterministic) {
  const Mesh m = prism(3, 40, 2);
  EXPECT_EQ(written(write_off, m), written(write_off, m));
  EXPECT_EQ(written(write_obj, m), written(write_obj, m));
}

// ---- round trips -----------------------------------------------------------------

TEST(Formats, OffRoundTripIsExact) {
  for (const Mesh& m : sample_meshes()) {
    EXPECT_TRUE(identical(read_text(MeshFormat::Off, written(write_off, m)), m));
  }
}

TEST(Formats, ObjRoundTripIsExact) {
  for (const Mesh& m : sample_meshes()) {
    EXPECT_TRUE(identical(read_text(MeshFormat::Obj, written(write_obj, m)), m));
  }
}

TEST(Formats, StlBinaryRoundTripIsFloatExact) {
  std::vector<Mesh> meshes = sample_meshes();
  meshes.back() = awkward_float_mesh();
  for (const Mesh& m : meshes) {
    EXPECT_TRUE(float_identical(m, read_text(MeshFormat::Stl, written(write_stl_binary, m))));
  }
}

TEST(Formats, StlAsciiRoundTripIsFloatExact) {
  std::vector<Mesh> meshes = sample_meshes();
  meshes.back() = awkward_float_mesh();
  for (const Mesh& m : meshes) {
    EXPECT_TRUE(float_identical(m, read_text(MeshFormat::Stl, written(write_stl_ascii, m))));
  }
}

// ---- STL -------------------------------------------------------------------------

TEST(Formats, BinaryStlWhoseHeaderStartsWithSolidIsBinary) {
  const Mesh m = cube_mesh({1, 2, 3}, false);
  std::string bytes = written(write_stl_binary, m);
  const char header[] = "solid cube, exported as binary";
  std::memcpy(bytes.data(), header, sizeof header - 1);
  const Mesh read = read_text(MeshFormat::Stl, bytes);
  EXPECT_TRUE(float_identical(m, read));
  EXPECT_TRUE(identical(read, read_text(MeshFormat::Stl, written(write_stl_binary, m))));
  // One byte short, the size no longer matches, so it is taken as ASCII: the
  // error then names a line.
  bytes.pop_back();
  EXPECT_EQ(error_of(MeshFormat::Stl, bytes).rfind("t.stl: line ", 0), 0u);
}

TEST(Formats, StlWeldingGivesBackTheClosedMesh) {
  const Mesh m = prism(5, 48, 3);
  ASSERT_EQ(m.vertices.size(), 96u);
  for (auto write : {write_stl_binary, write_stl_ascii}) {
    const Mesh read = read_text(MeshFormat::Stl, written(write, m));
    EXPECT_TRUE(check_manifold(read).ok()) << check_manifold(read).describe();
    EXPECT_EQ(read.vertices.size(), 96u);
    EXPECT_EQ(read.triangles.size(), m.triangles.size());
    EXPECT_EQ(genus(read), 0);
    EXPECT_NEAR(volume(read), volume(m), 1e-5 * volume(m));  // float rounding only
  }
}

TEST(Formats, StlWeldsInFirstSeenOrderAndMinusZeroWithZero) {
  const std::string text =
      "solid t\n"
      "facet normal 0 0 -1\nouter loop\nvertex 0 0 0\nvertex 0 1 0\nvertex 1 0 0\n"
      "endloop\nendfacet\n"
      "facet normal -1 0 0\nouter loop\nvertex -0 -0 0\nvertex 0 0 1\nvertex 0 1 0\n"
      "endloop\nendfacet\n"
      "endsolid t\n";
  const Mesh m = read_text(MeshFormat::Stl, text);
  ASSERT_EQ(m.vertices.size(), 4u);
  EXPECT_TRUE(same_bits(m.vertices[0].x, 0.0));  // the first-seen corner, +0
  EXPECT_EQ(m.vertices[1], (Vec3{0, 1, 0}));
  EXPECT_EQ(m.vertices[2], (Vec3{1, 0, 0}));
  EXPECT_EQ(m.vertices[3], (Vec3{0, 0, 1}));
  EXPECT_EQ(m.triangles, (std::vector<Triangle>{{0, 1, 2}, {0, 3, 1}}));
}

TEST(Formats, AsciiStlDetectionAndLeniency) {
  // White space before "solid", CRLF, upper-case keywords, several solids, a
  // leading '+', a float that underflows: all read.
  const std::string text =
      " \r\n\tSOLID a\r\n FACET NORMAL 0 0 0\r\n OUTER LOOP\r\n VERTEX 0 0 0\r\n"
      " VERTEX +1 0 1e-50\r\n VERTEX 0 1 0\r\n ENDLOOP\r\n ENDFACET\r\nENDSOLID a\r\n"
      "solid b\nfacet normal 0 0 1\nouter loop\nvertex 0 0 1\nvertex 1 0 1\nvertex 0 1 1\n"
      "endloop\nendfacet\nendsolid\n";
  const Mesh m = read_text(MeshFormat::Stl, text);
  ASSERT_EQ(m.vertices.size(), 6u);
  EXPECT_EQ(m.vertices[1], (Vec3{1, 0, 0}));
  EXPECT_EQ(m.triangles.size(), 2u);
  // "solidworks" is not "solid": a binary file of the wrong size.
  EXPECT_EQ(error_of(MeshFormat::Stl, "solidworks header"),
            "t.stl: byte 17: the file ends after 17 bytes: not ASCII STL (it does not start "
            "with 'solid'), and too short for binary STL (an 80-byte header and a 4-byte "
            "triangle count)");
}

TEST(Formats, StlErrorsNameTheByteOrLine) {
  // 0xFFFFFFFF triangles claimed in 100 bytes: refused from the size, before
  // any allocation (84 + 50 · 4294967295 = 214748364834).
  std::string huge(100, '\0');
  std::memset(huge.data() + 80, 0xff, 4);
  EXPECT_EQ(error_of(MeshFormat::Stl, huge),
            "t.stl: byte 80: the binary STL header claims 4294967295 triangles (214748364834 "
            "bytes) but the file has 100 bytes (truncated?); it is not ASCII STL either (it "
            "does not start with 'solid')");
  // A NaN as the y of the first corner of triangle 5: byte 84 + 4·50 + 12 + 4.
  std::string bytes = written(write_stl_binary, cube_mesh({1, 1, 1}, false));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(bytes.data() + 300, &nan, 4);
  EXPECT_EQ(error_of(MeshFormat::Stl, bytes),
            "t.stl: byte 300: triangle 5 has a coordinate that is not finite (nan)");
  EXPECT_EQ(error_of(MeshFormat::Stl, ""), "t.stl: byte 0: the file is empty");

  const std::string facet = "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n";
  EXPECT_EQ(error_of(MeshFormat::Stl, "solid t\n" + facet + "endloop\nendfacet\nendsolid\n"),
            "t.stl: line 6: the facet has 2 vertices, a triangle needs 3");
  EXPECT_EQ(error_of(MeshFormat::Stl, "solid t\n" + facet + "vertex 0 1 0\nendfacet\n"),
            "t.stl: line 7: expected 'endloop', got 'endfacet'");
  EXPECT_EQ(error_of(MeshFormat::Stl, "solid t\n" + facet + "vertex 0 x 0\n"),
            "t.stl: line 6: expected a number, got 'x'");
  EXPECT_EQ(error_of(MeshFormat::Stl, "solid t\n" + facet + "vertex 0 inf 0\n"),
            "t.stl: line 6: coordinate 'inf' is not finite");
  EXPECT_EQ(error_of(MeshFormat::Stl, "solid t\n" + facet + "vertex 0 1e39 0\n"),
            "t.stl: line 6: coordinate '1e39' is out of range");
  EXPECT_EQ(error_of(MeshFormat::Stl, "solid t\n" + facet),
            "t.stl: line 5: the file ends inside a facet");
  EXPECT_EQ(error_of(MeshFormat::Stl, "solid t\nendsolid t\n"),
            "t.stl: line 2: the ASCII STL has no facets");
}

// ---- OFF -------------------------------------------------------------------------

TEST(Formats, OffWithCommentsColoursQuadsAndAConcaveFace) {
  const Mesh m = read_mesh_file(kData / "good" / "l_prism.off");
  ASSERT_EQ(m.vertices.size(), 12u);
  for (std::size_t i = 0; i < 12; ++i) EXPECT_EQ(m.vertices[i], kLPrism[i]) << i;
  EXPECT_EQ(m.triangles.size(), 2u * 4 + 6u * 2);  // hexagons make 4, quads 2
  EXPECT_TRUE(check_manifold(m).ok()) << check_manifold(m).describe();
  EXPECT_EQ(volume(m), 3);          // integer corners: exact
  EXPECT_NEAR(area(m), 14, 1e-12);  // a fan of the caps would overlap and add area
}

TEST(Formats, OffCountsOnTheHeaderLineOrAfterComments) {
  const std::string tetra = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  for (const std::string& head : {std::string("OFF 4 4 6\n"), std::string("OFF\n4 4\n"),
                                  std::string("# c\n\nCOFF # c\n# c\n  4 4 0 # c\n\n")}) {
    const Mesh m = read_text(MeshFormat::Off, head + tetra);
    EXPECT_EQ(m.vertices.size(), 4u) << head;
    EXPECT_EQ(m.triangles, kTetraTriangles) << head;
    EXPECT_DOUBLE_EQ(volume(m), 1.0 / 6) << head;
  }
  std::string crlf = "OFF\r\n4 4 0\r\n" + tetra;
  for (std::size_t i = crlf.find('\n', 9); i != std::string::npos; i = crlf.find('\n', i + 2)) {
    crlf.insert(i, "\r");
  }
  EXPECT_EQ(read_text(MeshFormat::Off, crlf).triangles, kTetraTriangles);
}

TEST(Formats, TiltedConcavePolygonsAreTriangulatedInTheirPlane) {
  // The L prism turned 37° about (1, 2, 3): its faces are no longer in a
  // coordinate plane, so the reader must project onto each face's own plane.
  const Mat4 turn = test::rodrigues({1, 2, 3}, 37);
  std::string off = "OFF\n12 8 0\n", obj;
  char line[128];
  for (Vec3 v : kLPrism) {
    const Vec3 p = turn.apply_point(v);
    std::snprintf(line, sizeof line, "%.17g %.17g %.17g\n", p.x, p.y, p.z);
    off += line;
    obj += std::string("v ") + line;
  }
  for (const auto& f : kLPrismFaces) {
    off += std::to_string(f.size());
    obj += "f";
    for (int i : f) {
      off += " " + std::to_string(i);
      obj += " " + std::to_string(i - 12);  // relative indices
    }
    off += "\n";
    obj += "\n";
  }
  for (const Mesh& m : {read_text(MeshFormat::Off, off), read_text(MeshFormat::Obj, obj)}) {
    EXPECT_EQ(m.triangles.size(), 20u);
    EXPECT_TRUE(check_manifold(m).ok()) << check_manifold(m).describe();
    EXPECT_NEAR(volume(m), 3, 1e-12);
    EXPECT_NEAR(area(m), 14, 1e-12);
  }
}

TEST(Formats, OffErrorsNameTheLine) {
  const std::string v = "0.0 0.0 0.0\n1.0 0.0 0.0\n0.0 1.0 0.0\n";
  EXPECT_EQ(error_of(MeshFormat::Off, "OFF\n3 1 0\n" + v + "3 0 1 3\n"),
            "t.off: line 6: vertex index '3' is out of range (the file has 3 vertices, "
            "numbered from 0)");
  EXPECT_EQ(error_of(MeshFormat::Off, "OFF\n3 1 0\n" + v + "3 0 1 1\n"),
            "t.off: line 6: the face uses vertex 1 twice");
  EXPECT_EQ(error_of(MeshFormat::Off, "OFF\n3 1 0\n" + v + "2 0 1\n"),
            "t.off: line 6: a face needs at least 3 vertices, this one has 2");
  EXPECT_EQ(error_of(MeshFormat::Off, "OFF\n3 1 0\n" + v),
            "t.off: line 5: the file ends after 0 of 1 faces");
  // One vertex short: the face line is taken for the fourth vertex (OFF
  // cannot tell them apart), then the face is missing.
  EXPECT_EQ(error_of(MeshFormat::Off, "OFF\n4 1 0\n" + v + "3 0 1 2\n"),
            "t.off: line 6: the file ends after 0 of 1 faces");
  EXPECT_EQ(error_of(MeshFormat::Off, "PLY\n"),
            "t.off: line 1: expected the header 'OFF' or 'COFF', got 'PLY'");
  EXPECT_EQ(error_of(MeshFormat::Off, "OFF\n3 1 0\n0 0 nan\n1.0 0.0 0.0\n0.0 1.0 0.0\n3 0 1 2\n"),
            "t.off: line 3: coordinate 'nan' is not finite");
  // A bow tie: its edges (0,0)-(3,1) and (3,0)-(0,2) cross.
  EXPECT_EQ(error_of(MeshFormat::Off, "OFF\n4 1 0\n0 0 0\n3 1 0\n3 0 0\n0 2 0\n4 0 1 2 3\n"),
            "t.off: line 7: the 4-sided face is not a simple polygon in its plane (it crosses "
            "or touches itself, or repeats a corner)");
  EXPECT_EQ(error_of(MeshFormat::Off, "OFF\n4 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 0\n4 0 1 2 3\n"),
            "t.off: line 7: the 4-sided face has no area");
  // Counts are checked against the bytes that follow before anything is
  // reserved: 6 bytes a vertex, 8 a face at the least.
  EXPECT_EQ(error_of(MeshFormat::Off, "OFF\n4000000000 4000000000 0\n0 0 0\n"),
            "t.off: line 2: the header claims 4000000000 vertices and 4000000000 faces, more "
            "than the remaining 6 bytes of the file can hold");
}

// ---- OBJ -------------------------------------------------------------------------

TEST(Formats, ObjNegativeIndicesCornerFormsAndQuads) {
  const Mesh m = read_mesh_file(kData / "good" / "cube_quads.obj");
  ASSERT_EQ(m.vertices.size(), 8u);
  for (std::uint32_t i = 0; i < 8; ++i) {
    EXPECT_EQ(m.vertices[i], (Vec3{double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)}));
  }
  EXPECT_EQ(m.triangles.size(), 12u);
  EXPECT_TRUE(check_manifold(m).ok()) << check_manifold(m).describe();
  EXPECT_EQ(volume(m), 1);
  EXPECT_EQ(area(m), 6);

  const Mesh l = read_mesh_file(kData / "good" / "l_prism.obj");
  EXPECT_EQ(l.triangles.size(), 20u);
  EXPECT_EQ(volume(l), 3);
  EXPECT_NEAR(area(l), 14, 1e-12);
}

TEST(Formats, ObjIgnoresWhatASolidDoesNotNeed) {
  const Mesh m = read_text(MeshFormat::Obj,
                           "# c\nmtllib a.mtl\no x\ng y\ns 1\nusemtl m\nv 0 0 0 1\nv 1 0 0\n"
                           "v 0 1 0 0.5 0.5 0.5\nvt 0 0\nvn 0 0 1\nl 1 2\np 1\nfrobnicate 7\n"
                           "f 1/1/1 2/1/1 3/1/1 # c\n");
  EXPECT_EQ(m.vertices, (std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}));
  EXPECT_EQ(m.triangles, (std::vector<Triangle>{{0, 1, 2}}));
}

TEST(Formats, ObjErrorsNameTheLine) {
  const std::string v = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  EXPECT_EQ(error_of(MeshFormat::Obj, v + "f 0 1 2\n"),
            "t.obj: line 4: vertex index 0 in '0': OBJ counts vertices from 1");
  EXPECT_EQ(error_of(MeshFormat::Obj, v + "f -1 -2 -4\n"),
            "t.obj: line 4: vertex index '-4' is out of range: 3 vertices defined so far");
  EXPECT_EQ(error_of(MeshFormat::Obj, v + "f 1 2 4\n"),
            "t.obj: line 4: vertex index '4' is out of range: 3 vertices defined so far");
  EXPECT_EQ(error_of(MeshFormat::Obj, v + "f 1/2/3/4 2 3\n"),
            "t.obj: line 4: bad face corner '1/2/3/4': expected i, i/t, i//n or i/t/n");
  EXPECT_EQ(error_of(MeshFormat::Obj, v + "f 1 2 -3\n"),
            "t.obj: line 4: the face uses vertex 1 twice");
  EXPECT_EQ(error_of(MeshFormat::Obj, "v 0 0\n"),
            "t.obj: line 1: a vertex needs 3 coordinates, this one has 2");
  EXPECT_EQ(error_of(MeshFormat::Obj, v + "\n# no faces\n"),
            "t.obj: line 5: the file has no faces ('f' lines)");
  EXPECT_EQ(error_of(MeshFormat::Obj, "\n\n"),
            "t.obj: line 2: the file has only blank lines and comments");
  EXPECT_EQ(error_of(MeshFormat::Obj, ""), "t.obj: line 1: the file is empty");
}

// ---- limits and files ------------------------------------------------------------

TEST(Formats, LimitsAreRespected) {
  const Mesh cube = cube_mesh({1, 1, 1}, false);  // 12 triangles
  ReadLimits few;
  few.max_triangles = 11;
  EXPECT_EQ(error_of(MeshFormat::Stl, written(write_stl_binary, cube), ErrorCode::Limit, few),
            "t.stl: byte 80: 12 triangles are more than the limit of 11");
  EXPECT_EQ(error_of(MeshFormat::Stl, written(write_stl_ascii, cube), ErrorCode::Limit, few),
            "t.stl: line 79: more than the limit of 11 triangles");
  EXPECT_EQ(error_of(MeshFormat::Off, written(write_off, cube), ErrorCode::Limit, few),
            "t.off: line 2: 12 faces are more than the limit of 11 triangles");
  EXPECT_EQ(error_of(MeshFormat::Obj, written(write_obj, cube), ErrorCode::Limit, few),
            "t.obj: line 20: more than the limit of 11 triangles");
  ReadLimits small;
  small.max_bytes = 100;
  EXPECT_EQ(error_of(MeshFormat::Off, written(write_off, cube), ErrorCode::Limit, small),
            "t.off: byte 100: the input is larger than the limit of 100 bytes");

  test::TempDir dir;
  std::ofstream(dir / "cube.stl", std::ios::binary) << written(write_stl_binary, cube);
  try {
    read_mesh_file(dir / "cube.stl", small);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Limit);
    EXPECT_EQ(e.what(), (dir / "cube.stl").string() +
                            ": byte 100: the file has 684 bytes, more than the limit of 100");
  }
  EXPECT_EQ(read_mesh_file(dir / "cube.stl").triangles.size(), 12u);
}

TEST(Formats, FormatFromExtension) {
  EXPECT_EQ(format_from_extension("a/b.stl"), MeshFormat::Stl);
  EXPECT_EQ(format_from_extension("B.STL"), MeshFormat::Stl);
  EXPECT_EQ(format_from_extension("x.Off"), MeshFormat::Off);
  EXPECT_EQ(format_from_extension("x.tar.obj"), MeshFormat::Obj);
  EXPECT_EQ(format_from_extension("x.3MF"), MeshFormat::ThreeMf);
  EXPECT_EQ(format_from_extension("stl"), std::nullopt);
  EXPECT_EQ(format_from_extension(".stl"), std::nullopt);  // a hidden file with no extension
}

TEST(Formats, ReadMeshFileErrors) {
  test::TempDir dir;
  auto error = [](const fs::path& p) {
    try {
      read_mesh_file(p);
    } catch (const Error& e) {
      return std::pair{e.code(), std::string(e.what())};
    }
    return std::pair{ErrorCode::InvalidArgument, std::string("read")};
  };
  const std::string missing = (dir / "missing.off").string();
  EXPECT_EQ(error(missing),
            std::pair(ErrorCode::Io, missing + ": cannot open: No such file or directory"));
  fs::create_directories(dir / "folder.obj");
  EXPECT_EQ(
      error(dir / "folder.obj"),
      std::pair(ErrorCode::Io, (dir / "folder.obj").string() + ": cannot open: it is a folder"));
  EXPECT_EQ(error(dir / "part.ply"),
            std::pair(ErrorCode::Format,
                      (dir / "part.ply").string() +
                          ": unknown mesh format '.ply' (expected .stl, .off, .obj or .3mf)"));
}

// ---- corpus ----------------------------------------------------------------------

std::vector<fs::path> files_in(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.is_regular_file() && entry.path().filename().string()[0] != '.') {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

// What each broken file is refused with, after "<path>: ". Reviewed by hand:
// each message names the place and the problem.
const std::map<std::string, std::string> kBroken = {
    {"obj_bad_corner.obj", "line 5: bad face corner '1/1/1/1': expected i, i/t, i//n or i/t/n"},
    {"obj_comments_only.obj", "line 2: the file has only blank lines and comments"},
    {"obj_empty.obj", "line 1: the file is empty"},
    {"obj_face_two_vertices.obj", "line 5: a face needs at least 3 vertices, this one has 2"},
    {"obj_forward_reference.obj",
     "line 2: vertex index '2' is out of range: 1 vertex defined so far"},
    {"obj_huge_index.obj",
     "line 5: vertex index '99999999999999999999' is out of range: 4 vertices defined so far"},
    {"obj_index_out_of_range.obj",
     "line 5: vertex index '5' is out of range: 4 vertices defined so far"},
    {"obj_index_zero.obj", "line 5: vertex index 0 in '0': OBJ counts vertices from 1"},
    {"obj_inf.obj", "line 4: coordinate '-Infinity' is not finite"},
    {"obj_nan.obj", "line 3: coordinate 'NaN' is not finite"},
    {"obj_negative_past_start.obj",
     "line 5: vertex index '-5' is out of range: 4 vertices defined so far"},
    {"obj_no_faces.obj", "line 3: the file has no faces ('f' lines)"},
    {"obj_random.obj", "line 4: the file has no faces ('f' lines)"},
    {"obj_repeated_index.obj", "line 5: the face uses vertex 1 twice"},
    {"obj_text_index.obj",
     "line 5: bad face corner 'one': expected a vertex index (i, i/t, i//n or i/t/n)"},
    {"obj_vertex_two_coordinates.obj", "line 1: a vertex needs 3 coordinates, this one has 2"},
    {"off_bad_count.off", "line 2: the vertex count must be a whole number >= 0, got 'four'"},
    {"off_comments_only.off", "line 3: the file has only blank lines and comments"},
    {"off_empty.off", "line 1: the file is empty"},
    {"off_face_missing_index.off", "line 10: the face claims 4 vertices but lists 3"},
    {"off_face_two_vertices.off", "line 10: a face needs at least 3 vertices, this one has 2"},
    {"off_fewer_faces.off", "line 10: the file ends after 4 of 6 faces"},
    {"off_fewer_vertices.off",
     "line 2: the header claims 4 vertices and 1 face, more than the remaining 26 bytes of the "
     "file can hold"},
    {"off_flat_quad.off", "line 7: the 4-sided face has no area"},
    {"off_huge_counts.off",
     "line 2: the header claims 4294967295 vertices and 4294967295 faces, more than the remaining "
     "6 bytes of the file can hold"},
    {"off_index_out_of_range.off",
     "line 10: vertex index '4' is out of range (the file has 4 vertices, numbered from 0)"},
    {"off_inf.off", "line 6: coordinate 'inf' is not finite"},
    {"off_missing_counts.off", "line 1: the file ends before the vertex and face counts"},
    {"off_more_vertices_than_bytes.off",
     "line 2: the header claims 400 vertices and 1 face, more than the remaining 26 bytes of the "
     "file can hold"},
    {"off_nan.off", "line 4: coordinate 'nan' is not finite"},
    {"off_negative_index.off",
     "line 10: vertex index '-1' is out of range (the file has 4 vertices, numbered from 0)"},
    {"off_no_faces.off", "line 2: the file has no faces"},
    {"off_random.off",
     "line 1: expected the header 'OFF' or 'COFF', got "
     "'\\xc4\\xea\\xb0]5p\\x07\\xc62\\xf3\\xdb\\xb4\\x84\\x89\\x92MU+\\x08\\xfe'"},
    {"off_repeated_index.off", "line 10: the face uses vertex 1 twice"},
    {"off_self_crossing_quad.off",
     "line 7: the 4-sided face is not a simple polygon in its plane (it crosses or touches itself, "
     "or repeats a corner)"},
    {"off_text_coordinate.off", "line 5: expected a number, got 'one'"},
    {"off_trailing_content.off", "line 11: unexpected '3' after the last face"},
    {"off_two_coordinates.off", "line 5: a vertex needs 3 coordinates, this one has 2"},
    {"off_wrong_header.off", "line 1: expected the header 'OFF' or 'COFF', got 'OFX'"},
    {"stl_count_huge.stl",
     "byte 80: the binary STL header claims 4294967295 triangles (214748364834 bytes) but the file "
     "has 100 bytes (truncated?); it is not ASCII STL either (it does not start with 'solid')"},
    {"stl_count_larger_than_file.stl",
     "byte 80: the binary STL header claims 20 triangles (1084 bytes) but the file has 684 bytes "
     "(truncated?); it is not ASCII STL either (it does not start with 'solid')"},
    {"stl_count_smaller_than_file.stl",
     "byte 80: the binary STL header claims 3 triangles (234 bytes) but the file has 684 bytes; it "
     "is not ASCII STL either (it does not start with 'solid')"},
    {"stl_empty.stl", "byte 0: the file is empty"},
    {"stl_inf.stl", "byte 678: triangle 12 has a coordinate that is not finite (-inf)"},
    {"stl_nan.stl", "byte 300: triangle 5 has a coordinate that is not finite (nan)"},
    {"stl_random.stl",
     "byte 80: the binary STL header claims 1880717714 triangles (94035885784 bytes) but the file "
     "has 1000 bytes (truncated?); it is not ASCII STL either (it does not start with 'solid')"},
    {"stl_short_header.stl",
     "byte 50: the file ends after 50 bytes: not ASCII STL (it does not start with 'solid'), and "
     "too short for binary STL (an 80-byte header and a 4-byte triangle count)"},
    {"stl_solid_header_wrong_size.stl",
     "line 1: the file ends without 'endsolid' (truncated?); but the file holds NUL bytes, so it "
     "may be binary STL that starts with 'solid', whose header claims 12 triangles (684 bytes) in "
     "a file of 683"},
    {"stl_truncated.stl",
     "byte 80: the binary STL header claims 12 triangles (684 bytes) but the file has 354 bytes "
     "(truncated?); it is not ASCII STL either (it does not start with 'solid')"},
    {"stl_zero_triangles.stl", "byte 80: the binary STL has no triangles"},
    {"stla_float_overflow.stl", "line 5: coordinate '1e39' is out of range"},
    {"stla_four_vertices.stl", "line 7: the facet has more than 3 vertices, a triangle has 3"},
    {"stla_garbage_after_endsolid.stl",
     "line 87: expected 'solid' or the end of the file, got 'trailing'"},
    {"stla_inf.stl", "line 4: coordinate '-inf' is not finite"},
    {"stla_missing_endloop.stl", "line 7: expected 'endloop', got 'endfacet'"},
    {"stla_missing_normal.stl", "line 3: expected 'normal', got 'outer'"},
    {"stla_nan.stl", "line 20: coordinate 'nan' is not finite"},
    {"stla_no_facets.stl", "line 2: the ASCII STL has no facets"},
    {"stla_only_solid.stl", "line 1: the file ends without 'endsolid' (truncated?)"},
    {"stla_text_for_number.stl", "line 13: expected a number, got 'zero'"},
    {"stla_truncated.stl", "line 42: the file ends where 'endfacet' was expected"},
    {"stla_two_vertices.stl", "line 6: the facet has 2 vertices, a triangle needs 3"},
};

TEST(Corpus, BrokenFilesAreRefusedWithOneLineMessages) {
  const std::vector<fs::path> files = files_in(kData / "broken");
  EXPECT_GE(files.size(), 30u);
  std::size_t checked = 0;
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.filename().string());
    EXPECT_LT(fs::file_size(file), 4096u);
    std::string message;
    try {
      read_mesh_file(file);
      ADD_FAILURE() << "read without an error";
      continue;
    } catch (const Error& e) {
      EXPECT_TRUE(e.code() == ErrorCode::Format || e.code() == ErrorCode::Io);
      message = e.what();
    }
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    const std::string prefix = file.string() + ": ";
    ASSERT_EQ(message.rfind(prefix, 0), 0u) << message;
    EXPECT_TRUE(message.find(": line ") != std::string::npos ||
                message.find(": byte ") != std::string::npos)
        << message;
    const auto expected = kBroken.find(file.filename().string());
    if (expected == kBroken.end()) {
      ADD_FAILURE() << "no expected message: {\"" << file.filename().string() << "\", \""
                    << message.substr(prefix.size()) << "\"},";
    } else {
      EXPECT_EQ(message.substr(prefix.size()), expected->second);
      ++checked;
    }
  }
  EXPECT_EQ(checked, kBroken.size());  // no stale entries
}

TEST(Corpus, GoodFilesRead) {
  struct Expected {
    std::size_t vertices, triangles;
    double volume;
  };
  const std::map<std::string, Expected> expected = {
      {"cube_ascii.stl", {8, 12, 1}},
      {"cube_binary.stl", {8, 12, 1}},
      {"cube_quads.obj", {8, 12, 1}},
      {"cube_solid_header.stl", {8, 12, 1}},
      {"l_prism.obj", {12, 20, 3}},
      {"l_prism.off", {12, 20, 3}},
      {"tetra_counts_on_header.off", {4, 4, 1.0 / 6}},
      {"tetra_crlf.stl", {4, 4, 1.0 / 6}},
  };
  const std::vector<fs::path> files = files_in(kData / "good");
  EXPECT_EQ(files.size(), expected.size());
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.filename().string());
    const auto e = expected.find(file.filename().string());
    ASSERT_NE(e, expected.end());
    const Mesh m = read_mesh_file(file);
    EXPECT_EQ(m.vertices.size(), e->second.vertices);
    EXPECT_EQ(m.triangles.size(), e->second.triangles);
    EXPECT_DOUBLE_EQ(volume(m), e->second.volume);
    EXPECT_TRUE(check_manifold(m).ok()) << check_manifold(m).describe();
  }
}

TEST(Corpus, OpenAndNonManifoldFilesParseButAreNotManifold) {
  // Readers do not judge topology: these read, and check_manifold says why
  // they are no solids. Counts by hand:
  // - the box misses its top: the 4 top edges have one side;
  // - edge 1-2 carries 3 triangles, two of them running 1→2 (2 overused), and
  //   the other 6 edges are boundaries;
  // - the tetrahedron's last face is flipped: its 3 edges run the same way as
  //   their neighbours', each counted on both triangles (6).
  struct Expected {
    std::size_t boundary, overused;
  };
  const std::map<std::string, Expected> expected = {
      {"open_box.off", {4, 0}}, {"nonmanifold_edge.obj", {6, 2}}, {"flipped_face.stl", {0, 6}}};
  const std::vector<fs::path> files = files_in(kData / "parses_but_open");
  EXPECT_EQ(files.size(), expected.size());
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.filename().string());
    const auto e = expected.find(file.filename().string());
    ASSERT_NE(e, expected.end());
    const ManifoldReport r = check_manifold(read_mesh_file(file));
    EXPECT_FALSE(r.ok());
    EXPECT_EQ(r.boundary_edges, e->second.boundary);
    EXPECT_EQ(r.overused_edges, e->second.overused);
    EXPECT_EQ(r.bad_indices, 0u);
  }
}

}  // namespace
}  // namespace versor
