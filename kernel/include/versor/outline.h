// 2D files: SVG and DXF outlines in and out. Readers are hostile-input safe
// like the mesh readers: every count and number is checked, sizes are
// bounded, and bad input is an Error naming the file and the place.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <versor/geometry.h>
#include <versor/polygon.h>

namespace versor {

enum class OutlineFormat { Svg, Dxf };

// .svg or .dxf (any case), else nothing.
std::optional<OutlineFormat> outline_format_from_extension(const std::filesystem::path& path);

// Writes the polygon's rings (millimetres) atomically, %.17g coordinates:
// SVG, one path filled even-odd on a page that is the polygon's bounding
// box (so read back, the box's lower left corner is at the origin); DXF,
// closed LWPOLYLINEs on layer 0 (read back exactly where they were).
void write_outline(const std::filesystem::path& path, const Polygon2& p, OutlineFormat format);
// The file's text as write_outline would write it.
std::string svg_text(const Polygon2& p);
std::string dxf_text(const Polygon2& p);

struct OutlineRead {
  Resolution resolution;  // curves (SVG Béziers and arcs, DXF ARC, CIRCLE, bulges)
  std::string layer;      // DXF: only this layer; empty: every layer
};

// The closed outlines of the file, millimetres, as polygons to unite: one
// per SVG element (its rings even-odd, as fill-rule evenodd), one for a DXF
// (all its rings even-odd: a ring inside another is a hole).
// SVG: <path>, <rect>, <circle>, <ellipse>, <polygon>, <polyline> in any
// <g>, with transform attributes; user units to mm by the root's width,
// height and viewBox (96 px to the inch without units, as CSS); y flipped so
// the page's lower left corner is the origin. DXF: LWPOLYLINE, POLYLINE,
// LINE, ARC and CIRCLE; lines and arcs are chained end to end into rings.
// Numbers must be finite and within ±1e9 (the 2D booleans' range, with room
// for transforms). Throws Error(Io) for an unreadable file, Error(Format)
// for malformed content, Error(Geometry) for an outline that does not close,
// naming the file (and line).
std::vector<Polygon2> read_outline(const std::filesystem::path& path, const OutlineRead& options);
// The same from text in memory (`name` for messages): the fuzz entry points.
std::vector<Polygon2> parse_svg(std::string_view text, const OutlineRead& options,
                                const std::string& name);
Polygon2 parse_dxf(std::string_view text, const OutlineRead& options, const std::string& name);

}  // namespace versor
