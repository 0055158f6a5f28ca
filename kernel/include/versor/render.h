// Pictures of meshes: a software rasterizer (no display, no GPU) and PNG.
//
// Every triangle is drawn with a depth buffer, shaded by its own normal
// (Lambert: a little ambient light plus one directional light from above
// and left of the camera; a face seen from its back is lit as its front,
// so flat 2D regions and open meshes show both sides), and outlined where
// the surface folds or ends. The same meshes and options give the same
// pixels, on any machine: nothing depends on threads or timing.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include <versor/color.h>
#include <versor/mesh.h>
#include <versor/vec.h>

namespace versor {

// @name Cameras

// Where the camera looks from, as azimuth and elevation in degrees about
// the model's center: azimuth 0 looks from -y (the front) toward +y, 90
// from +x (the right side), 180 from +y, -90 from -x; elevation 90 looks
// down from +z, -90 up from -z. The screen's right is (cos az, sin az, 0);
// its up is the direction toward the camera crossed with right.
enum class View { Iso, Front, Back, Left, Right, Top, Bottom };

// "iso", "front", ... ; nullopt for any other text.
std::optional<View> parse_view(std::string_view name);

struct Camera {
  double azimuth = 45;  // degrees
  // degrees; the iso view's is atan(1/√2) = 35.264°, so it looks along (-1, 1, -1)
  double elevation = 35.264389682754654;
  // From the model's center, in model units; 0: far enough that the model's
  // bounding sphere fits the picture (perspective only: an orthographic
  // picture is framed by the model's bounds whatever the distance).
  double distance = 0;
};
Camera camera_for(View view);

struct RenderOptions {
  int width = 800, height = 600;  // pixels: each side 1..kMaxRenderSide, kMaxRenderPixels in all
  Camera camera;
  // Orthographic: the model's bounding box, projected on the screen, fills
  // kFill of the picture's width or height (whichever is reached first),
  // centered. Perspective (the default): a vertical field of view of
  // kFieldOfView degrees, looking at the box's center.
  bool ortho = false;
  Color background{1, 1, 1, 1};  // alpha below 1 makes the PNG RGBA
  bool outline = true;           // dark lines at silhouettes and folds
};
inline constexpr int kMaxRenderSide = 8192;
inline constexpr long long kMaxRenderPixels = 1LL << 25;  // 32 Mpx: about 400 MB while drawing
inline constexpr double kFill = 0.9;
inline constexpr double kFieldOfView = 30;

// Throws Error(InvalidArgument) for a size out of range, a camera that is
// not finite, or a distance that is negative.
void check_render_options(const RenderOptions& o);

// One thing to draw: a mesh in world coordinates and its colour (alpha is
// ignored: parts are drawn opaque).
struct RenderItem {
  const Mesh* mesh = nullptr;
  Color color{0.976, 0.843, 0.173, 1};  // OpenSCAD's default face colour, #f9d72c
};

// The projection a picture uses, so tests and tools can find a point.
struct Projection {
  Vec3 right, up, toward;  // unit screen axes in the world; toward the camera
  Vec3 center;             // the model's center (its bounding box's)
  bool ortho = false;
  // Orthographic: pixels per model unit and the projected center (u0, v0)
  // of the box. Perspective: the eye and the focal length in pixels.
  double scale = 1, u0 = 0, v0 = 0;
  Vec3 eye;
  double focal = 1;
  int width = 0, height = 0;
  // Pixel coordinates (x right, y down, (0, 0) the top-left corner of the
  // top-left pixel, whose center is (0.5, 0.5)) and the depth in front of
  // the camera (orthographic: along -toward from the center).
  Vec3 project(Vec3 p) const;
};
// The projection that frames `box` (not empty) under the options.
Projection frame(const Box& box, const RenderOptions& options);

// @name Pictures

// 8-bit channels, rows top to bottom; rgba.size() == 4·width·height.
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;
  bool has_alpha = false;  // the background is not opaque: write RGBA
};

// Draws the items. Throws Error(InvalidArgument) for bad options or when
// there is nothing to draw (no item has a triangle).
Image render(const std::vector<RenderItem>& items, const RenderOptions& options);

// @name PNG

// Whether the path names a picture (.png, any case) rather than a mesh file.
bool is_image_file(const std::filesystem::path& path);

// PNG (libpng): 8-bit RGB, or RGBA when has_alpha; no time or text chunks,
// so the same image gives the same bytes. Throws Error(Io) when libpng fails.
std::vector<std::uint8_t> encode_png(const Image& image);
void write_png(std::ostream& out, const Image& image);

}  // namespace versor
