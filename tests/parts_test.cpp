// Multi-part files: 3MF written by Versor (libzip) and read back by lib3mf,
// and the coloured OFF (COFF) and OBJ + MTL writers.
#include <versor/error.h>
#include <versor/export.h>
#include <versor/geometry.h>
#include <versor/io.h>

#include <cstdlib>
#include <ctime>
#include <sstream>

#include "support.h"

namespace versor {
namespace {

// Coordinates a float holds exactly (what the export contract writes), on
// non-round values so that a digit lost anywhere would show.
Mesh float_exact(Mesh m) {
  for (Vec3& v : m.vertices) v = round_to_float(v);
  return m;
}

std::vector<Part> two_parts() {
  Part lid{"lid", Color{1, 0, 0, 1},
           float_exact(transformed(cube_mesh({10.1, 20.2, 3.3}, false),
                                   Mat4::translation({0.1, 1.0 / 3, -7.77})))};
  Part knob{"knob & \"cap\" <2>", Color{0, 128 / 255.0, 1, 64 / 255.0},
            float_exact(sphere_mesh(2.345, 24))};
  return {lid, knob};
}

std::string bytes_of(const std::vector<Part>& parts) {
  std::ostringstream out;
  write_3mf(out, parts);
  return out.str();
}

std::vector<Part> parts_of(const std::string& bytes) {
  std::istringstream in(bytes);
  return read_3mf(in, "model.3mf");
}

TEST(ThreeMf, TwoColouredPartsReadBackThroughLib3mf) {
  test::TempDir dir;
  const auto parts = two_parts();
  write_3mf(dir / "model.3mf", parts);
  // lib3mf reads it in strict mode (any warning is an error): the package
  // and the model are valid as lib3mf judges them.
  const std::vector<Part> back = read_3mf(dir / "model.3mf");
  ASSERT_EQ(back.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    SCOPED_TRACE(parts[i].name);
    EXPECT_EQ(back[i].name, parts[i].name);
    ASSERT_TRUE(back[i].color.has_value());
    EXPECT_EQ(*back[i].color, *parts[i].color);
    EXPECT_EQ(back[i].mesh.vertices, parts[i].mesh.vertices);  // bit for bit
    EXPECT_EQ(back[i].mesh.triangles, parts[i].mesh.triangles);
    EXPECT_NO_THROW(check_printable(back[i].mesh, Precision::Float));
  }
}

TEST(ThreeMf, WriteReadWriteIsByteIdentical) {
  const std::string first = bytes_of(two_parts());
  const std::string second = bytes_of(parts_of(first));
  EXPECT_EQ(first, second);
  EXPECT_EQ(first.compare(0, 4, "PK\x03\x04"), 0);  // a zip
  for (const char* entry : {"[Content_Types].xml", "_rels/.rels", "3D/3dmodel.model"}) {
    EXPECT_NE(first.find(entry), std::string::npos) << entry;
  }
}

TEST(ThreeMf, BytesDoNotDependOnTheTimeZone) {
  const char* old = std::getenv("TZ");
  const std::string saved = old ? old : "";
  const std::string utc = (setenv("TZ", "UTC", 1), tzset(), bytes_of(two_parts()));
  const std::string tokyo = (setenv("TZ", "Asia/Tokyo", 1), tzset(), bytes_of(two_parts()));
  if (old) {
    setenv("TZ", saved.c_str(), 1);
  } else {
    unsetenv("TZ");
  }
  tzset();
  EXPECT_EQ(utc, tokyo);
}

TEST(ThreeMf, UncolouredAndUnnamedParts) {
  std::vector<Part> parts{{"", std::nullopt, float_exact(cube_mesh({1, 2, 3}, true))}};
  const auto back = parts_of(bytes_of(parts));
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].name, "");
  EXPECT_FALSE(back[0].color.has_value());
  EXPECT_EQ(back[0].mesh.vertices, parts[0].mesh.vertices);
}

TEST(ThreeMf, DoubleCoordinatesReadBackAsTheNearestFloat) {
  // The file keeps the double; lib3mf holds floats.
  std::vector<Part> parts{{"third", std::nullopt, cube_mesh({1.0 / 3, 1, 1}, false)}};
  const auto back = parts_of(bytes_of(parts));
  EXPECT_EQ(back[0].mesh.vertices, float_exact(parts[0].mesh).vertices);
}

TEST(ThreeMf, RefusesBadInputClearly) {
  EXPECT_THROW(bytes_of({}), Error);
  EXPECT_THROW(bytes_of({{"empty", std::nullopt, Mesh{}}}), Error);
  try {
    parts_of("this is not a zip file");
    ADD_FAILURE() << "read garbage";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Format);
    EXPECT_EQ(std::string(e.what()).rfind("model.3mf: ", 0), 0u) << e.what();
  }
  // A cut-off package.
  const std::string whole = bytes_of(two_parts());
  EXPECT_THROW(parts_of(whole.substr(0, whole.size() / 2)), Error);
  test::TempDir dir;
  EXPECT_THROW(read_3mf(dir / "missing.3mf"), Error);
}

const std::filesystem::path k3mf = std::filesystem::path(VERSOR_TEST_DATA) / "3mf";

TEST(ThreeMf, ReadsUnitsComponentsTransformsAndColourGroups) {
  // data/3mf/make_3mf_corpus.py: a unit tetrahedron in inches, turned 90°
  // about z and moved by (10, 20, 30) as a component, moved by (0, 0, 1)
  // as a build item; its colour from an m:colorgroup.
  const auto parts = read_3mf(k3mf / "components_inch.3mf");
  ASSERT_EQ(parts.size(), 1u);
  EXPECT_EQ(parts[0].name, "assembly");
  const Mesh& m = parts[0].mesh;
  ASSERT_EQ(m.vertices.size(), 4u);
  const double in = 25.4;
  // (x, y, z) -> (-y, x, z) + (10, 20, 31), in inches.
  EXPECT_TRUE(test::near(m.vertices[0], in * Vec3{10, 20, 31}, 1e-9));
  EXPECT_TRUE(test::near(m.vertices[1], in * Vec3{10, 21, 31}, 1e-9));
  EXPECT_TRUE(test::near(m.vertices[2], in * Vec3{9, 20, 31}, 1e-9));
  EXPECT_TRUE(test::near(m.vertices[3], in * Vec3{10, 20, 32}, 1e-9));
  EXPECT_NEAR(volume(m), in * in * in / 6, 1e-12 * in * in * in);
  // The colour sits on the component's object, not on the assembly.
  EXPECT_FALSE(parts[0].color.has_value());
}

TEST(ThreeMf, BrokenPackagesAreFormatErrors) {
  for (const char* name : {"nan_vertex.3mf", "bad_index.3mf", "no_triangles.3mf",
                           "missing_object.3mf", "truncated.3mf"}) {
    SCOPED_TRACE(name);
    try {
      read_3mf(k3mf / name);
      ADD_FAILURE() << "read a broken package";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::Format) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  }
}

// What fuzz_3mf found (tests/fuzz/corpus/3mf): a part claiming 4 GB made
// the size check read the archive's entry name after closing the archive
// (use after free, under ASan); a part claiming 1.5 GB had that much
// allocated before a byte was unpacked (5 s and 1.4 GB for a 0.9 KB file).
TEST(ThreeMf, FuzzFindingsAreClearErrors) {
  namespace fs = std::filesystem;
  const fs::path corpus = fs::path(VERSOR_TEST_DATA) / ".." / "fuzz" / "corpus" / "3mf";
  const struct {
    const char* file;
    ErrorCode code;
    const char* message;  // after the path
  } cases[] = {
      {"uaf_part_size_over_limit.3mf", ErrorCode::Limit,
       ": its part '3D/3dmodel.model' unpacks to more than the limit of 2147483648 bytes"},
      {"claims_1_5_gb_part.3mf", ErrorCode::Format,
       ": ZIP file contains inconsistencies. It might load with errors or incorrectly."},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.file);
    try {
      read_3mf(corpus / c.file);
      ADD_FAILURE() << "read it";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), c.code);
      EXPECT_EQ(std::string(e.what()), (corpus / c.file).string() + c.message);
    }
  }
}

TEST(PartsOff, ColouredPartsWriteCoff) {
  const auto parts = two_parts();
  std::ostringstream out;
  write_off(out, parts);
  const std::string text = out.str();
  EXPECT_EQ(text.rfind("COFF\n", 0), 0u);
  // The lid's first vertex carries red.
  std::ostringstream first;
  const Vec3 v = parts[0].mesh.vertices[0];
  first.precision(17);
  first << v.x << ' ' << v.y << ' ' << v.z << " 1 0 0 1\n";
  EXPECT_NE(text.find(first.str()), std::string::npos) << first.str();
  // Both parts read back as one mesh of both.
  std::istringstream in(text);
  const Mesh m = read_off(in, "parts.off");
  EXPECT_EQ(m.vertices.size(), parts[0].mesh.vertices.size() + parts[1].mesh.vertices.size());
  EXPECT_EQ(m.triangles.size(), parts[0].mesh.triangles.size() + parts[1].mesh.triangles.size());
  EXPECT_EQ(m.vertices.back(), parts[1].mesh.vertices.back());
  EXPECT_NEAR(volume(m), volume(parts[0].mesh) + volume(parts[1].mesh), 1e-9);

  std::ostringstream plain;
  write_off(plain, {{"a", std::nullopt, parts[0].mesh}});
  std::ostringstream single;
  write_off(single, parts[0].mesh);
  EXPECT_EQ(plain.str(), single.str());
}

TEST(PartsObj, ObjectsAndMaterials) {
  const auto parts = two_parts();
  std::ostringstream obj, mtl;
  write_obj(obj, mtl, "model.mtl", parts);
  const std::string o = obj.str(), m = mtl.str();
  EXPECT_EQ(o.rfind("mtllib model.mtl\n", 0), 0u);
  EXPECT_NE(o.find("o lid\n"), std::string::npos);
  EXPECT_NE(o.find("usemtl lid\n"), std::string::npos);
  EXPECT_NE(o.find("o knob_&_\"cap\"_<2>\n"), std::string::npos) << o.substr(0, 200);
  EXPECT_EQ(m.find("newmtl lid\nKd 1 0 0\nd 1\n"), 0u) << m;
  EXPECT_NE(
      m.find("newmtl knob_&_\"cap\"_<2>\nKd 0 0.50196078431372548 1\nd 0.25098039215686274\n"),
      std::string::npos)
      << m;
  // The geometry reads back whole, indices running over both parts.
  std::istringstream in(o);
  const Mesh all = read_obj(in, "model.obj");
  EXPECT_NEAR(volume(all), volume(parts[0].mesh) + volume(parts[1].mesh), 1e-9);

  test::TempDir dir;
  write_obj(dir / "model.obj", parts);
  EXPECT_EQ(test::read_file(dir / "model.obj"), o);
  EXPECT_EQ(test::read_file(dir / "model.mtl"), m);
}

}  // namespace
}  // namespace versor
