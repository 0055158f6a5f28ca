// The shape tree's nodes (model/node.h): a mesh's exact solid, the
// planned evaluation of a boolean, a general affine map.
#include "model/node.h"

#include <algorithm>

#include <versor/eval.h>
#include <versor/parallel.h>

#include "geometry/validate.h"

namespace versor {

Solid MeshNode::solid(const Budget&) const {
  std::call_once(once_, [this] {
    Solid s = Solid::from_mesh(*mesh_);
    const SelfIntersections si = find_self_intersections(*mesh_);
    if (si.pairs > 0) {
      fail(ErrorCode::Geometry,
           kind_ + " intersects itself (" + std::to_string(si.pairs) +
               " pairs of triangles cross, first near " + to_string(si.sample) +
               "), so it has no inside a boolean could use; untangle it in a mesh tool "
               "(repair() welds and orients, it does not remove crossings)");
    }
    solid_ = std::move(s);
  });
  return *solid_;
}

BooleanNode::BooleanNode(BoolOp op, std::vector<Shape> operands)
    : op_(op), operands_(std::move(operands)) {
  if (operands_.empty()) fail(ErrorCode::InvalidArgument, "a boolean needs at least one shape");
  for (const Shape& s : operands_) {
    if (s.dim() != Dim::Three) {
      fail(ErrorCode::InvalidArgument,
           "cannot mix 2D and 3D shapes in one boolean (" + s.kind() + ")");
    }
  }
}

std::string BooleanNode::kind() const {
  return std::string(name_of(op_)) + " of " + std::to_string(operands_.size());
}

// A script's `a + b + c + d` is ((a + b) + c) + d: evaluated as written it
// is the left-to-right chain the plan exists to avoid. An operand that is an
// unplaced, not yet evaluated boolean of the same kind contributes its
// operands instead (a union's to a union, an intersection's to an
// intersection; a difference's first operand leads, and its subtrahends
// join ours, as do the operands of a union we subtract). Explicitly, without
// recursion, as chains can be thousands long.
std::vector<Shape> BooleanNode::flattened() const {
  std::vector<Shape> out;
  // (shape, whether it is this difference's leading operand)
  std::vector<std::pair<Shape, bool>> todo;
  for (std::size_t i = operands_.size(); i-- > 0;)
    todo.emplace_back(operands_[i], op_ == BoolOp::Difference && i == 0);
  while (!todo.empty()) {
    auto [s, lead] = std::move(todo.back());
    todo.pop_back();
    const auto* inner = dynamic_cast<const BooleanNode*>(&s.node());
    // (An evaluated one is kept whole, unless it has parts meeting at a
    // point only, which no later boolean takes.)
    const bool open = inner && s.transform().is_identity() && !s.color() && s.name().empty() &&
                      (!inner->evaluated_.load() || inner->result_->pinch());
    BoolOp want = op_;
    if (op_ == BoolOp::Difference) want = lead ? BoolOp::Difference : BoolOp::Union;
    if (!open || inner->op_ != want) {
      out.push_back(std::move(s));
      continue;
    }
    const auto& ops = inner->operands_;
    for (std::size_t i = ops.size(); i-- > 0;) todo.emplace_back(ops[i], lead && i == 0);
  }
  return out;
}

Solid BooleanNode::solid(const Budget& budget) const {
  std::call_once(once_, [&] {
    // An operand that repeats an earlier one (the same node with the same
    // record) is evaluated once and, as union and intersection are
    // idempotent, used once; a difference subtracting its first operand
    // again is empty.
    const std::vector<Shape> operands = flattened();
    std::vector<Shape> distinct;
    for (const Shape& s : operands) {
      const bool repeat = std::any_of(distinct.begin(), distinct.end(), [&](const Shape& d) {
        return &d.node() == &s.node() && d.transform() == s.transform();
      });
      if (!repeat) {
        distinct.push_back(s);
      } else if (op_ == BoolOp::Difference && &s.node() == &operands.front().node() &&
                 s.transform() == operands.front().transform()) {
        result_ = Solid();
        return;
      }
    }
    // Operands (exact placements, nested booleans) are independent.
    std::vector<Solid> parts(distinct.size());
    parallel_for(
        parts.size(), [&](std::size_t i) { parts[i] = to_solid(distinct[i], budget); }, budget);
    switch (op_) {
      case BoolOp::Union:
        result_ = unite_all(std::move(parts), budget);
        break;
      case BoolOp::Intersection:
        result_ = intersect_all(std::move(parts), budget);
        break;
      case BoolOp::Difference: {
        const Solid first = parts.front();
        parts.erase(parts.begin());
        result_ = subtract_all(first, std::move(parts), budget);
        break;
      }
    }
    evaluated_ = true;
  });
  budget.check_triangles(result_->triangles(), "the " + kind());
  return *result_;
}

Mesh MatrixNode::mesh(const Budget& budget) const {
  return transformed(to_mesh(child_, budget), m_);
}
Polygon2 MatrixNode::polygon(const Budget& budget) const {
  return transformed(to_polygon(child_, budget), m_);
}

Solid MatrixNode::solid(const Budget& budget) const {
  std::call_once(once_, [&] { solid_ = to_solid(child_, budget).transformed(m_); });
  return *solid_;
}

}  // namespace versor
