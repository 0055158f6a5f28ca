// Text as 2D outlines: fonts found by fontconfig, shaped by HarfBuzz (kerning,
// ligatures, right-to-left), glyph outlines read by FreeType and flattened
// like circles. No FreeType, HarfBuzz or fontconfig type appears here.
#pragma once

#include <string>
#include <vector>

#include <versor/geometry.h>
#include <versor/polygon.h>

namespace versor {

// OpenSCAD's text() parameters and meanings.
struct TextLayout {
  std::string text;  // UTF-8
  // Roughly the ascent of capitals: the em square is size / 0.72 (OpenSCAD's
  // 100 points to the inch), so Liberation Sans capitals are about `size` tall.
  double size = 10;
  // A fontconfig pattern: "Liberation Sans", "Liberation Sans:style=Bold",
  // "DejaVu Serif:style=Italic". Empty: Liberation Sans, or fontconfig's
  // default when that is missing.
  std::string font;
  std::string halign = "left";      // left, center, right: by the advance
  std::string valign = "baseline";  // baseline, top, center, bottom: by the outlines
  double spacing = 1;               // multiplies each glyph's advance
  std::string direction;            // ltr, rtl, ttb, btt; empty: from the script
  std::string language = "en";      // BCP 47, for shaping
  std::string script;               // ISO 15924 ("latin", "arab"); empty: from the text
  // Each curve of an outline gets ceil(circle_segments(size) / 8) segments
  // (at least 1; so an "o" has about as many as a circle), or with tol (and
  // no fn) as many as keep its chord error within tol.
  Resolution resolution;
};

struct TextOutlines {
  // One polygon per glyph (even-odd rings, as the font draws them), placed:
  // the caller unites them (glyphs may overlap).
  std::vector<Polygon2> glyphs;
  std::string font_file;  // the font fontconfig chose
  std::string family;
};

// Throws Error(InvalidArgument) for bad parameters or a font that fontconfig
// does not have (naming the font it would have used instead), Error(Io) for
// a font file FreeType cannot read.
TextOutlines text_outlines(const TextLayout& layout);

// The font families fontconfig finds, sorted, each once.
std::vector<std::string> font_families();

}  // namespace versor
