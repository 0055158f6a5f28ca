// Colours of parts, as slicers and viewers read them: components in 0..1.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace versor {

struct Color {
  double r = 1, g = 1, b = 1, a = 1;
  friend bool operator==(const Color&, const Color&) = default;
};

// A CSS/SVG colour name ("tomato", any case; OpenSCAD's set), "#rgb",
// "#rgba", "#rrggbb" or "#rrggbbaa"; nullopt when the text is none of them.
std::optional<Color> parse_color(std::string_view text);

// Throws Error(InvalidArgument) unless every component is finite and in 0..1.
Color checked_color(double r, double g, double b, double a = 1);

// How to_hex writes: capital digits, alpha even when opaque.
struct Hex {
  bool upper = false;
  bool alpha = false;
};
// "#rrggbb", or "#rrggbbaa" when alpha is below 1 (or style.alpha), for
// messages and file formats: each channel round(255·c), clamped to 0..255.
std::string to_hex(const Color& c, Hex style = {});

}  // namespace versor
