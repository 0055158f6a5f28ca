// Pictures (versor/render.h) and -o FILE.png: what the pixels show, checked
// against projections worked out here from the documented camera (azimuth,
// elevation, the kFill framing, the field of view), not through the code
// under test; PNG files decoded with libpng.
#include <versor/error.h>
#include <versor/eval.h>
#include <versor/export.h>
#include <versor/io.h>
#include <versor/render.h>
#include <versor/shape.h>

#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

#include "cli.h"
#include "support.h"

namespace versor {
namespace {

namespace fs = std::filesystem;

struct Pixel {
  int r, g, b, a;
};

Pixel at(const Image& im, int x, int y) {
  const std::uint8_t* p = &im.rgba[4 * (static_cast<std::size_t>(y) * im.width + x)];
  return {p[0], p[1], p[2], p[3]};
}

bool is_background(Pixel p) {
  return p.r == 255 && p.g == 255 && p.b == 255;
}

// The pixel bounds of everything that is not background, and its count.
struct Covered {
  int x0 = INT32_MAX, y0 = INT32_MAX, x1 = -1, y1 = -1;
  long count = 0;
};
template <class Keep>
Covered covered(const Image& im, Keep keep) {
  Covered c;
  for (int y = 0; y < im.height; ++y) {
    for (int x = 0; x < im.width; ++x) {
      if (!keep(at(im, x, y))) continue;
      c.x0 = std::min(c.x0, x), c.x1 = std::max(c.x1, x);
      c.y0 = std::min(c.y0, y), c.y1 = std::max(c.y1, y);
      ++c.count;
    }
  }
  return c;
}
Covered drawn(const Image& im) {
  return covered(im, [](Pixel p) { return !is_background(p); });
}

Image picture(const std::vector<std::pair<Shape, std::optional<Color>>>& shapes,
              const RenderOptions& o) {
  std::vector<Mesh> meshes;
  for (const auto& s : shapes) meshes.push_back(to_mesh(s.first));
  std::vector<RenderItem> items;
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    RenderItem item{&meshes[i]};
    if (shapes[i].second) item.color = *shapes[i].second;
    items.push_back(item);
  }
  return render(items, o);
}

RenderOptions ortho(View view, int w = 800, int h = 600) {
  RenderOptions o;
  o.width = w;
  o.height = h;
  o.ortho = true;
  o.camera = camera_for(view);
  return o;
}

// The decoded PNG, with libpng's simplified reading API, as RGBA.
struct Decoded {
  png_uint_32 width = 0, height = 0, format = 0;
  std::vector<std::uint8_t> rgba;
};
Decoded decode(const std::string& bytes) {
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  Decoded d;
  EXPECT_TRUE(png_image_begin_read_from_memory(&png, bytes.data(), bytes.size())) << png.message;
  d.width = png.width;
  d.height = png.height;
  d.format = png.format;
  png.format = PNG_FORMAT_RGBA;
  d.rgba.resize(PNG_IMAGE_SIZE(png));
  EXPECT_TRUE(png_image_finish_read(&png, nullptr, d.rgba.data(), 0, nullptr)) << png.message;
  return d;
}
Image as_image(const Decoded& d) {
  return {static_cast<int>(d.width), static_cast<int>(d.height), d.rgba, false};
}
// The IHDR chunk's colour type byte (PNG specification 11.2.2: after the
// 8-byte signature, length, "IHDR", width, height, bit depth).
int colour_type(const std::string& png) {
  return static_cast<unsigned char>(png.at(25));
}
int bit_depth(const std::string& png) {
  return static_cast<unsigned char>(png.at(24));
}

// The documented camera, written out again: toward the camera
// (cos el sin az, -cos el cos az, sin el), right (cos az, sin az, 0), up =
// toward x right. Returns the scale an orthographic picture of `box` gets:
// kFill of the limiting side over the projected box's extent on it.
double ortho_scale(const Box& box, double az_deg, double el_deg, int w, int h) {
  const double az = test::radians(az_deg), el = test::radians(el_deg);
  const Vec3 toward{std::cos(el) * std::sin(az), -std::cos(el) * std::cos(az), std::sin(el)};
  const Vec3 right{std::cos(az), std::sin(az), 0};
  const Vec3 up = cross(toward, right);
  double u0 = 1e300, u1 = -1e300, v0 = 1e300, v1 = -1e300;
  for (int i = 0; i < 8; ++i) {
    const Vec3 c{(i & 1) ? box.max.x : box.min.x, (i & 2) ? box.max.y : box.min.y,
                 (i & 4) ? box.max.z : box.min.z};
    u0 = std::min(u0, dot(c, right)), u1 = std::max(u1, dot(c, right));
    v0 = std::min(v0, dot(c, up)), v1 = std::max(v1, dot(c, up));
  }
  return 0.9 * std::min(w / (u1 - u0), h / (v1 - v0));
}

TEST(Render, CubeFromTheFrontIsItsProjectedRectangle) {
  // A 10 mm cube, orthographic, from the front, 800x600: its 10x10 face
  // fills 0.9 of the height, 54 pixels a millimetre, centered: x 130..670,
  // y 30..570, so pixel centers 130.5 .. 669.5 and 30.5 .. 569.5.
  const Image im = picture({{Shape::cube({10, 10, 10}), {}}}, ortho(View::Front));
  ASSERT_EQ(im.width, 800);
  ASSERT_EQ(im.height, 600);
  const Covered c = drawn(im);
  EXPECT_EQ(c.x0, 130);
  EXPECT_EQ(c.x1, 669);
  EXPECT_EQ(c.y0, 30);
  EXPECT_EQ(c.y1, 569);
  EXPECT_EQ(c.count, 540L * 540);  // filled: no hole in the rectangle
  // A box 20 wide and 10 high from the front: the width limits (800/20 ·
  // 0.9 = 36 px/mm), 720 x 360 pixels.
  const Covered wide = drawn(picture({{Shape::cube({20, 5, 10}), {}}}, ortho(View::Front)));
  EXPECT_EQ(wide.x1 - wide.x0 + 1, 720);
  EXPECT_EQ(wide.y1 - wide.y0 + 1, 360);
  EXPECT_EQ(wide.count, 720L * 360);
  // From the right (looking along -x) the same box shows its 5 x 10 side.
  const Covered side = drawn(picture({{Shape::cube({20, 5, 10}), {}}}, ortho(View::Right)));
  EXPECT_EQ(side.x1 - side.x0 + 1, 270);  // 0.9 · 600 / 10 = 54 px/mm: 5 mm, 10 mm
  EXPECT_EQ(side.y1 - side.y0 + 1, 540);
}

TEST(Render, ColoursAreThePartsOwn) {
  const Color red{1, 0, 0, 1}, blue{0, 0, 1, 1};
  const Image im = picture({{Shape::cube({10, 10, 10}), red}}, RenderOptions{});
  const Covered all = drawn(im);
  ASSERT_GT(all.count, 10000);
  // Shaded and outlined, but nothing but red.
  const Covered reds = covered(im, [](Pixel p) { return p.r > 0 && p.g == 0 && p.b == 0; });
  EXPECT_EQ(reds.count, all.count);
  // Two parts side by side keep their colours: red on the left, blue right.
  const Shape left = Shape::cube({10, 10, 10}), right = left.translated({20, 0, 0});
  const Image two = picture({{left, red}, {right, blue}}, ortho(View::Front));
  const Covered r = covered(two, [](Pixel p) { return p.r > 2 * p.b && p.r > 2 * p.g; });
  const Covered b = covered(two, [](Pixel p) { return p.b > 2 * p.r && p.b > 2 * p.g; });
  EXPECT_EQ(r.count, b.count);
  EXPECT_GT(r.count, 10000);
  EXPECT_LT(r.x1, 400);
  EXPECT_GE(b.x0, 400);
  // Uncoloured parts get the default colour, which is no red.
  const Image plain = picture({{left, {}}}, ortho(View::Front));
  const Pixel mid = at(plain, 400, 300);
  EXPECT_GT(mid.g, 150) << mid.r << " " << mid.g << " " << mid.b;
}

TEST(Render, ASphereFromAnyViewIsADiscOfItsRadius) {
  // fn = 64: the silhouette's polygon is within 0.12 % of r = 10.
  const Shape ball = Shape::sphere(10, Resolution{.fn = 64});
  const Box box = bounds(to_mesh(ball));
  struct Look {
    double az, el;
  };
  const std::vector<Look> looks{{45, 35.264389682754654},
                                {0, 0},
                                {180, 0},
                                {-90, 0},
                                {90, 0},
                                {0, 90},
                                {0, -90},
                                {30, 20},
                                {200, -50}};
  for (const Look& l : looks) {
    RenderOptions o;
    o.ortho = true;
    o.camera = {l.az, l.el};
    const Image im = picture({{ball, {}}}, o);
    const Covered c = drawn(im);
    const double expected = 10 * ortho_scale(box, l.az, l.el, 800, 600);
    const double radius = std::sqrt(static_cast<double>(c.count) / std::numbers::pi);
    EXPECT_NEAR(radius, expected, 2) << l.az << "," << l.el;
    EXPECT_NEAR((c.x1 - c.x0 + 1) / 2.0, expected, 2) << l.az << "," << l.el;
    EXPECT_NEAR((c.y1 - c.y0 + 1) / 2.0, expected, 2) << l.az << "," << l.el;
    EXPECT_NEAR((c.x0 + c.x1 + 1) / 2.0, 400, 1.5);
    EXPECT_NEAR((c.y0 + c.y1 + 1) / 2.0, 300, 1.5);
  }
  // Perspective from 60 mm: the cone of sight touching the sphere has half
  // angle asin(r/d), so the disc's radius is f·r/√(d² − r²) with
  // f = 300 / tan 15° (a 30° field of view across the 600 pixels).
  RenderOptions p;
  p.camera = {30, 20, 60};
  const Covered c = drawn(picture({{ball, {}}}, p));
  const double f = 300 / std::tan(test::radians(15));
  EXPECT_NEAR(std::sqrt(static_cast<double>(c.count) / std::numbers::pi),
              f * 10 / std::sqrt(60 * 60 - 10 * 10), 2);
}

TEST(Render, TheDepthBufferHidesWhatIsBehind) {
  const Color red{1, 0, 0, 1};
  const Shape big = Shape::cube({10, 10, 10});
  const Shape small =
      Shape::cube({2, 2, 2}).translated({4, 12, 4});  // behind it, seen from the front
  auto reds = [](const Image& im) {
    return covered(im, [](Pixel p) { return p.r > 2 * p.g + 20; }).count;
  };
  // Whichever is drawn first, the front view shows none of the red cube.
  EXPECT_EQ(reds(picture({{small, red}, {big, {}}}, ortho(View::Front))), 0);
  EXPECT_EQ(reds(picture({{big, {}}, {small, red}}, ortho(View::Front))), 0);
  RenderOptions persp;
  persp.camera = camera_for(View::Front);
  EXPECT_EQ(reds(picture({{small, red}, {big, {}}}, persp)), 0);
  // From the back it is in front: its 2 x 2 face, at the scale of the
  // 10 x 14 x 10 scene from behind (0.9 · 600 / 10 = 54 px/mm).
  const long seen = reds(picture({{small, red}, {big, {}}}, ortho(View::Back)));
  EXPECT_EQ(seen, 108L * 108);
}

TEST(Render, FlatShapesAndEmptyScenes) {
  // A 2D circle, drawn flat in z = 0, from the top by default (export_parts).
  test::TempDir dir;
  const Shape disc = Shape::circle(10, Resolution{.fn = 128});
  ExportOptions e;
  e.render.ortho = true;
  const Exported done = export_parts(dir / "disc.png", {{"", disc}}, e);
  EXPECT_EQ(done.summary.rfind("800x600 picture of ", 0), 0u) << done.summary;
  const Covered c = drawn(as_image(decode(test::read_file(dir / "disc.png"))));
  EXPECT_NEAR(std::sqrt(static_cast<double>(c.count) / std::numbers::pi), 270,
              2);  // 0.9 · 600 / 20 = 27 px/mm
  // Seen edge on (from the front) a flat region has no pixels' worth of
  // height: nearly nothing is drawn, and that is no error.
  e.camera_set = true;
  e.render.camera = camera_for(View::Front);
  EXPECT_NO_THROW(export_parts(dir / "edge.png", {{"", disc}}, e));
  // Nothing to draw is an error, and no file appears.
  const Shape none =
      Shape::boolean(BoolOp::Difference, {Shape::cube({1, 1, 1}), Shape::cube({3, 3, 3}, true)});
  try {
    export_parts(dir / "none.png", {{"", none}}, {});
    ADD_FAILURE() << "an empty picture was written";
  } catch (const Error& err) {
    EXPECT_EQ(std::string(err.what()),
              (dir / "none.png").string() + ": nothing to draw (the shapes are empty)");
  }
  EXPECT_FALSE(fs::exists(dir / "none.png"));
  EXPECT_THROW(render({}, RenderOptions{}), Error);
}

TEST(Render, OptionsOutOfRangeAreRefused) {
  for (auto [w, h] : {std::pair{0, 0}, {100000, 100000}, {8192, 8192}, {-1, 10}}) {
    RenderOptions o;
    o.width = w;
    o.height = h;
    EXPECT_THROW(check_render_options(o), Error) << w << "x" << h;
  }
  RenderOptions o;
  o.camera.elevation = 91;
  EXPECT_THROW(check_render_options(o), Error);
  o.camera = {0, 0, -1};
  EXPECT_THROW(check_render_options(o), Error);
  EXPECT_EQ(parse_view("top"), View::Top);
  EXPECT_EQ(parse_view("sideways"), std::nullopt);
}

// ---- the command line -----------------------------------------------------------

using test::Outcome;
using test::versor_cmd;

fs::path script(const test::TempDir& dir, const std::string& name, const std::string& source) {
  test::write_file(dir / name, source);
  return dir / name;
}

TEST(RenderCommand, PngDecodesAndIsTheSameEveryRun) {
  test::TempDir dir;
  const fs::path s = script(dir, "cube.lua", "return cube(10):color('red')\n");
  const fs::path a = dir / "a.png", b = dir / "b.png";
  const Outcome r = versor_cmd({s.string(), "-o", a.string(), "--size", "320x200"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.rfind("wrote " + a.string() +
                            ": 320x200 picture of 12 triangles, bounds (0, 0, "
                            "0) to (10, 10, 10)",
                        0),
            0u)
      << r.out;
  const std::string bytes = test::read_file(a);
  const Decoded d = decode(bytes);
  EXPECT_EQ(d.width, 320u);
  EXPECT_EQ(d.height, 200u);
  EXPECT_EQ(d.format, static_cast<png_uint_32>(PNG_FORMAT_RGB));
  EXPECT_EQ(colour_type(bytes), PNG_COLOR_TYPE_RGB);
  EXPECT_EQ(bit_depth(bytes), 8);
  // What the file shows is the red cube.
  const Image im = as_image(d);
  const Covered reds = covered(im, [](Pixel p) { return p.r > 0 && p.g == 0 && p.b == 0; });
  EXPECT_EQ(reds.count, drawn(im).count);
  EXPECT_GT(reds.count, 5000);
  ASSERT_EQ(versor_cmd({s.string(), "-o", b.string(), "--size", "320x200"}).status, 0);
  EXPECT_EQ(test::read_file(b), bytes);
  // A transparent background makes it RGBA, the corners clear.
  ASSERT_EQ(versor_cmd({s.string(), "-o", b.string(), "--background", "none"}).status, 0);
  const std::string clear = test::read_file(b);
  EXPECT_EQ(colour_type(clear), PNG_COLOR_TYPE_RGB_ALPHA);
  EXPECT_EQ(as_image(decode(clear)).rgba[3], 0);
}

TEST(RenderCommand, ViewsAndCamerasFromTheCommandLine) {
  test::TempDir dir;
  const fs::path s = script(dir, "cube.lua", "return cube(10)\n");
  const fs::path out = dir / "front.png";
  ASSERT_EQ(versor_cmd({s.string(), "-o", out.string(), "--view", "front", "--ortho"}).status, 0);
  Covered c = drawn(as_image(decode(test::read_file(out))));
  EXPECT_EQ(c.x0, 130);
  EXPECT_EQ(c.x1, 669);
  EXPECT_EQ(c.y0, 30);
  EXPECT_EQ(c.y1, 569);
  // The same from --camera 0,0.
  ASSERT_EQ(versor_cmd({s.string(), "-o", out.string(), "--camera", "0,0", "--ortho"}).status, 0);
  EXPECT_EQ(drawn(as_image(decode(test::read_file(out)))).count, 540L * 540);
  // Perspective from 100 mm in front of the center: the front face at
  // 95 mm spans f · 10 / 95 pixels, f = 300 / tan 15°.
  ASSERT_EQ(versor_cmd({s.string(), "-o", out.string(), "--camera", "0,0,100"}).status, 0);
  c = drawn(as_image(decode(test::read_file(out))));
  const double side = 300 / std::tan(test::radians(15)) * 10 / 95;
  EXPECT_NEAR(c.x1 - c.x0 + 1, side, 1);
  EXPECT_NEAR(c.y1 - c.y0 + 1, side, 1);
}

TEST(RenderCommand, BadPictureRequestsKeepTheEarlierFile) {
  test::TempDir dir;
  const fs::path s = script(dir, "cube.lua", "return cube(10)\n");
  const fs::path out = dir / "m.png";
  ASSERT_EQ(versor_cmd({s.string(), "-o", out.string()}).status, 0);
  const std::string before = test::read_file(out);
  const fs::path empty = script(dir, "empty.lua", "local a = cube(1)\nreturn a - cube(3, true)\n");
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<Case> cases{
      {{s.string(), "-o", out.string(), "--size", "0x0"},
       "versor: --size 0x0: picture size 0x0 is out of range (each side 1 to 8192, at most "
       "33554432 pixels)\n"},
      {{s.string(), "-o", out.string(), "--size", "100000x100000"},
       "versor: --size 100000x100000: picture size 100000x100000 is out of range (each side 1 to "
       "8192, at most 33554432 pixels)\n"},
      {{s.string(), "-o", out.string(), "--size", "big"},
       "versor: --size big: give the picture's size as WIDTHxHEIGHT, such as 800x600\n"},
      {{s.string(), "-o", out.string(), "--view", "sideways"},
       "versor: --view sideways: unknown view (use iso, front, back, left, right, top or "
       "bottom)\n"},
      {{s.string(), "-o", out.string(), "--camera", "10"},
       "versor: --camera 10: give azimuth,elevation[,distance] in degrees\n"},
      {{s.string(), "-o", out.string(), "--background", "mauvish"},
       "versor: --background mauvish: not a colour (a CSS name, #rrggbb, #rrggbbaa or none)\n"},
      {{empty.string(), "-o", out.string()},
       empty.string() + ":2: " + out.string() + ": nothing to draw (the shapes are empty)\n"},
  };
  for (const Case& c : cases) {
    const Outcome r = versor_cmd(c.args);
    EXPECT_EQ(r.status, 1) << c.args.back();
    EXPECT_EQ(r.err, c.message);
    EXPECT_EQ(test::read_file(out), before) << c.args.back();
  }
}

TEST(RenderCommand, SeveralOutputsFromOneRun) {
  test::TempDir dir;
  const fs::path s = script(dir, "two.lua",
                            "return {lid = cube(10):color('red'), base = cube(10):translate(20, "
                            "0, 0):color('blue')}\n");
  const fs::path stl = dir / "m.stl", png = dir / "m.png", mf = dir / "m.3mf";
  const Outcome r = versor_cmd({s.string(), "-o", mf.string(), "-o", png.string(), "-o",
                                stl.string(), "--view", "front", "--ortho"});
  ASSERT_EQ(r.status, 0) << r.err;
  // One 3MF of both, one picture of both, an STL each.
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 4) << r.out;
  EXPECT_EQ(read_3mf(mf).size(), 2u);
  EXPECT_NEAR(volume(read_mesh_file(dir / "m-base.stl")), 1000, 1e-9);
  EXPECT_NEAR(volume(read_mesh_file(dir / "m-lid.stl")), 1000, 1e-9);
  const Image im = as_image(decode(test::read_file(png)));
  const Covered reds = covered(im, [](Pixel p) { return p.r > 2 * p.b && p.r > 2 * p.g; });
  const Covered blues = covered(im, [](Pixel p) { return p.b > 2 * p.r && p.b > 2 * p.g; });
  EXPECT_EQ(reds.count, blues.count);
  EXPECT_LT(reds.x1, blues.x0);  // red at x 0..10, blue at 20..30
  // When one output cannot be made, none is written, even those before it.
  const std::string before = test::read_file(png);
  const fs::path flat = script(dir, "flat.lua", "return circle(5)\n");
  const Outcome f = versor_cmd({flat.string(), "-o", png.string(), "-o", stl.string()});
  EXPECT_EQ(f.status, 1);
  EXPECT_NE(f.err.find("is 2D; extrude it to get a solid"), std::string::npos) << f.err;
  EXPECT_EQ(test::read_file(png), before);
  EXPECT_FALSE(fs::exists(stl));
}

}  // namespace
}  // namespace versor
