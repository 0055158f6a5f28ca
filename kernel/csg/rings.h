// Separating Clipper's output rings where they still meet (private to
// csg/; used by clip_clipper.cpp, implemented in rings.cpp). Points are on
// Clipper's integer grid (coordinates times kClipScale).
#pragma once

#include <optional>
#include <vector>

#include <polyclipping/clipper.hpp>

#include <versor/vec.h>

namespace versor::clip_detail {

// Puts vertices into the edges that pass them: with reach 0 the vertices
// lying exactly inside an edge, with reach r > 0 every vertex whose square
// of half-width r grid units an edge passes through (snap rounding).
// Returns whether any vertex was put in.
bool put_vertices_into_edges(std::vector<ClipperLib::Path>& rings, ClipperLib::cInt reach);

// Whether no two edges cross properly (meeting at a point or overlapping
// along a line is left to separate()).
bool crossing_free(const std::vector<ClipperLib::Path>& rings);

// Rings (filled region on the left of every edge), unscaled, in which no
// point repeats, or nothing when the rings overlap in a way this cannot
// resolve.
std::optional<std::vector<std::vector<Vec2>>> separate(const std::vector<ClipperLib::Path>& rings);

}  // namespace versor::clip_detail
