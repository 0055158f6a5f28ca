// The triangle budget of one primitive or extrusion (private to geometry/).
#pragma once

#include <string>

#include <versor/error.h>
#include <versor/geometry.h>

namespace versor {

// Throws before anything is allocated when `triangles` would exceed
// kMaxPrimitiveTriangles.
inline void check_triangle_budget(double triangles, const std::string& what) {
  if (triangles > static_cast<double>(kMaxPrimitiveTriangles)) {
    fail(ErrorCode::Limit,
         what + " would have " + format_number(triangles) + " triangles, more than the limit of " +
             std::to_string(kMaxPrimitiveTriangles) + " for one shape (use a lower fn)");
  }
}

}  // namespace versor
