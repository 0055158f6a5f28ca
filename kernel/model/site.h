// The one place an error found while evaluating a shape gets the script
// site of the shape (private to model/: evaluation and export use it).
#pragma once

#include <exception>
#include <new>

#include <versor/error.h>
#include <versor/shape.h>

namespace versor {

// Runs f; an Error without a site leaves with the site of `s` (where the
// script made it), so a failure found later — at export, in a query —
// names the line that made the shape. Another library's exception (CGAL's
// preconditions, ...) becomes Error(Geometry) naming the shape's kind.
template <class F>
auto at_site(const Shape& s, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const Error& e) {
    if (!e.site().empty() || s.site().empty()) throw;
    throw Error(e.code(), e.what(), s.site());
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& e) {
    throw Error(ErrorCode::Geometry, s.kind() + " failed: " + e.what(), s.site());
  }
}

}  // namespace versor
