// The two exact boolean engines behind csg.h's n-ary operations (private to
// the kernel): CGAL's planned corefinement (csg/plan.cpp) and the
// plane-based engine (csg/plane_*.{h,cpp}), chosen by Budget::engine.
#pragma once

#include <vector>

#include <versor/budget.h>
#include <versor/csg.h>

namespace versor {

namespace cgal {
Solid unite_all(std::vector<Solid> operands, const Budget& budget);
Solid intersect_all(std::vector<Solid> operands, const Budget& budget);
Solid subtract_all(const Solid& from, std::vector<Solid> subtrahends, const Budget& budget);
}  // namespace cgal

// The same budget with the CGAL engine: what the plane engine falls back to.
Budget with_cgal(const Budget& budget);

// The note a fallback leaves for people ("the plane engine cannot ...").
void note_fallback(const Budget& budget, const std::string& what, const std::string& why);

}  // namespace versor
