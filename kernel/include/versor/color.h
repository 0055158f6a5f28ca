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

// "#rrggbb" or "#rrggbbaa" (alpha below 1), for messages and file formats.
std::string to_hex(const Color& c);

}  // namespace versor
