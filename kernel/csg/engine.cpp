// csg.h's n-ary booleans: the plane engine in one pass over all operands, or
// CGAL's plan; the plane engine falls back to CGAL, with a note, for what it
// cannot take exactly (an operand that snapping to its grid would fold).
#include "csg/engine.h"

#include <versor/error.h>

#include <string>

#include "csg/plane_mesh.h"

namespace versor {
namespace {

// first op (rest...), as one expression of leaves 0..n-1.
plane::Expression flat(BoolOp op, std::size_t n) {
  plane::Expression ex;
  ex.nodes.push_back({false, 0, op, {}});
  for (std::uint32_t i = 0; i < n; ++i) {
    ex.nodes[0].children.push_back(i + 1);
    ex.nodes.push_back({true, i, BoolOp::Union, {}});
  }
  return ex;
}

std::optional<Solid> plane_combine(BoolOp op, const std::vector<Solid>& parts,
                                   const Budget& budget) {
  std::vector<plane::Operand> ops;
  for (const Solid& s : parts) ops.push_back(plane::operand_of(s));
  try {
    return plane::solid_of(plane::evaluate(ops, flat(op, parts.size()), budget));
  } catch (const plane::Unsupported& e) {
    note_fallback(budget, std::string("this ") + name_of(op), e.what());
    return std::nullopt;
  }
}

}  // namespace

Budget with_cgal(const Budget& budget) {
  Budget b = budget;
  b.engine = Budget::Engine::Cgal;
  return b;
}

void note_fallback(const Budget& budget, const std::string& what, const std::string& why) {
  budget.note("note: the plane engine cannot take " + what + " exactly (" + why +
              "); CGAL's corefinement computes it instead");
}

Solid unite_all(std::vector<Solid> operands, const Budget& budget) {
  if (budget.engine == Budget::Engine::Plane) {
    std::erase_if(operands, [](const Solid& s) { return s.empty(); });
    if (operands.size() <= 1) return operands.empty() ? Solid() : operands.front();
    if (auto r = plane_combine(BoolOp::Union, operands, budget)) return *r;
  }
  return cgal::unite_all(std::move(operands), with_cgal(budget));
}

Solid intersect_all(std::vector<Solid> operands, const Budget& budget) {
  if (budget.engine == Budget::Engine::Plane) {
    if (operands.empty()) return {};
    for (const Solid& s : operands)
      if (s.empty()) return {};
    if (operands.size() == 1) return operands.front();
    if (auto r = plane_combine(BoolOp::Intersection, operands, budget)) return *r;
  }
  return cgal::intersect_all(std::move(operands), with_cgal(budget));
}

Solid subtract_all(const Solid& from, std::vector<Solid> subtrahends, const Budget& budget) {
  if (budget.engine == Budget::Engine::Plane) {
    if (from.empty()) return from;
    std::erase_if(subtrahends, [](const Solid& s) { return s.empty(); });
    if (subtrahends.empty()) return from;
    std::vector<Solid> all{from};
    all.insert(all.end(), subtrahends.begin(), subtrahends.end());
    if (auto r = plane_combine(BoolOp::Difference, all, budget)) return *r;
  }
  return cgal::subtract_all(from, std::move(subtrahends), with_cgal(budget));
}

}  // namespace versor
