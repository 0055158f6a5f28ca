// STL writing and atomic file replacement (the export contract: export_test.cpp).
#include <versor/error.h>
#include <versor/export.h>
#include <versor/geometry.h>
#include <versor/io.h>

#include <cstring>
#include <sstream>

#include "support.h"

namespace versor {
namespace {

namespace fs = std::filesystem;

// A minimal binary STL reader, written here so the writer is checked by
// something other than itself.
struct StlFacet {
  float normal[3], v[3][3];
};
std::vector<StlFacet> parse_binary_stl(const std::string& bytes) {
  std::uint32_t n;
  std::memcpy(&n, bytes.data() + 80, 4);
  std::vector<StlFacet> out(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    const char* p = bytes.data() + 84 + 50 * i;
    std::memcpy(out[i].normal, p, 12);
    std::memcpy(out[i].v, p + 12, 36);
  }
  return out;
}

TEST(Stl, BinaryLayoutHeaderAndNormals) {
  const Mesh m = cube_mesh({1, 2, 3}, false);
  std::ostringstream s;
  write_stl_binary(s, m);
  const std::string bytes = s.str();
  ASSERT_EQ(bytes.size(), 84u + 50u * 12u);
  EXPECT_NE(bytes.compare(0, 5, "solid"), 0);  // never mistaken for ASCII
  const auto facets = parse_binary_stl(bytes);
  double signed_volume = 0;
  for (const StlFacet& f : facets) {
    const Vec3 a{f.v[0][0], f.v[0][1], f.v[0][2]}, b{f.v[1][0], f.v[1][1], f.v[1][2]},
        c{f.v[2][0], f.v[2][1], f.v[2][2]}, n{f.normal[0], f.normal[1], f.normal[2]};
    EXPECT_NEAR(norm(n), 1, 1e-7);
    const Vec3 w = cross(b - a, c - a);
    EXPECT_NEAR(dot(n, w / norm(w)), 1, 1e-7);  // normal agrees with CCW winding
    signed_volume += dot(a, cross(b, c)) / 6;
  }
  EXPECT_NEAR(signed_volume, 6, 1e-12);
}

TEST(Stl, SameMeshSameBytes) {
  const Mesh m = linear_extrude(circle_polygon(3, 40), {.height = 2});
  std::ostringstream a, b;
  write_stl_binary(a, m);
  write_stl_binary(b, m);
  EXPECT_EQ(a.str(), b.str());
}

TEST(Stl, AsciiUsesNineDigitsOfTheStoredFloat) {
  Mesh m = cube_mesh({1, 1, 1}, false);
  m.vertices[7] = {0.1, 1.0 / 3, 1};
  std::ostringstream s;
  write_stl_ascii(s, m);
  const std::string text = s.str();
  EXPECT_EQ(text.rfind("solid versor\n", 0), 0u);
  EXPECT_NE(text.find("vertex 0.100000001 0.333333343 1\n"), std::string::npos) << text;
  EXPECT_NE(text.find("endsolid versor\n"), std::string::npos);
}

TEST(AtomicFile, FailureLeavesTheOldFileAndNoTemporary) {
  test::TempDir dir;
  const fs::path out = dir / "part.stl";
  write_file_atomically(out, [](std::ostream& o) { o << "good"; });
  EXPECT_EQ(test::read_file(out), "good");
  EXPECT_THROW(write_file_atomically(out,
                                     [](std::ostream& o) {
                                       o << "half";
                                       throw Error(ErrorCode::Geometry, "stop");
                                     }),
               Error);
  EXPECT_EQ(test::read_file(out), "good");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1);
}

TEST(AtomicFile, UnwritablePlacesNameTheFile) {
  test::TempDir dir;
  try {
    write_file_atomically(dir / "missing" / "x.stl", [](std::ostream&) {});
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Io);
    EXPECT_NE(std::string(e.what()).find("missing/x.stl"), std::string::npos) << e.what();
  }
  EXPECT_THROW(write_file_atomically(dir.path(), [](std::ostream&) {}), Error);
}

}  // namespace
}  // namespace versor
