// PNG through libpng's simplified write API (png_image): 8-bit RGB or RGBA,
// no time or text chunks, so the bytes depend on the pixels only.
#include <png.h>

#include <versor/error.h>
#include <versor/render.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <string>

namespace versor {

bool is_image_file(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".png";
}

std::vector<std::uint8_t> encode_png(const Image& image) {
  const std::size_t pixels = static_cast<std::size_t>(image.width) * image.height;
  if (image.width < 1 || image.height < 1 || image.rgba.size() != 4 * pixels)
    fail(ErrorCode::InvalidArgument, "PNG: the image has no pixels or the wrong number of them");
  // The RGB picture without its alpha channel when the background is opaque.
  std::vector<std::uint8_t> rgb;
  const std::uint8_t* data = image.rgba.data();
  const int channels = image.has_alpha ? 4 : 3;
  if (!image.has_alpha) {
    rgb.resize(3 * pixels);
    for (std::size_t i = 0; i < pixels; ++i) std::memcpy(&rgb[3 * i], &image.rgba[4 * i], 3);
    data = rgb.data();
  }
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = image.has_alpha ? PNG_FORMAT_RGBA : PNG_FORMAT_RGB;
  const auto stride = static_cast<png_int_32>(channels * image.width);
  png_alloc_size_t bytes = 0;
  std::vector<std::uint8_t> out;
  // First the size, then the bytes.
  if (png_image_write_to_memory(&png, nullptr, &bytes, 0, data, stride, nullptr)) {
    out.resize(bytes);
    if (png_image_write_to_memory(&png, out.data(), &bytes, 0, data, stride, nullptr)) {
      out.resize(bytes);
      return out;
    }
  }
  const std::string message = png.message;
  png_image_free(&png);
  fail(ErrorCode::Io, "PNG: libpng failed: " + message);
}

void write_png(std::ostream& out, const Image& image) {
  const std::vector<std::uint8_t> bytes = encode_png(image);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
}

}  // namespace versor
