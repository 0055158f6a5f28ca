// The shape tree's nodes (model/node.h): a mesh's exact solid, the
// planned evaluation of a boolean, a general affine map.
#include "model/node.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <deque>
#include <optional>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include <versor/eval.h>
#include <versor/parallel.h>

#include "csg/engine.h"
#include "csg/plane_mesh.h"
#include "geometry/validate.h"
#include "model/site.h"

namespace versor {

Solid MeshNode::solid(const Budget& budget) const {
  std::call_once(once_, [&] {
    Solid s = Solid::from_mesh(*mesh_);
    const SelfIntersections si =
        trusted_ ? SelfIntersections{} : find_self_intersections(*mesh_, budget);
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

const Mesh& MeshNode::checked_mesh(const Budget& budget) const {
  solid(budget);
  return *mesh_;
}

namespace {

// The shapes a node destructor let go of while an outer one on this thread
// is still releasing: destroying a shape whose node is the last holder of a
// long chain would otherwise recurse once a link, through shared_ptr
// destructors, and overflow the stack.
thread_local std::vector<Shape>* releasing = nullptr;

// Drops `shapes`, and the chains below them, one node at a time.
void release(std::vector<Shape>& shapes) noexcept {
  if (releasing) {
    for (Shape& s : shapes) releasing->push_back(std::move(s));
    shapes.clear();
    return;
  }
  std::vector<Shape> pending = std::move(shapes);
  releasing = &pending;
  while (!pending.empty()) {
    // Its node's destructor, if this was the last holder, appends its own
    // operands to `pending` instead of destroying them in place.
    const Shape last = std::move(pending.back());
    pending.pop_back();
  }
  releasing = nullptr;
}

thread_local std::shared_ptr<GeometryMemory> installed;

// shared_primitive's nodes on this thread, and when to drop the expired ones.
struct Primitives {
  std::unordered_map<std::string, std::weak_ptr<const Node>> nodes;
  std::size_t prune_at = 1024;
};
thread_local Primitives primitives;

}  // namespace

GeometryScope::GeometryScope(std::shared_ptr<GeometryMemory> memory)
    : saved_(std::exchange(installed, std::move(memory))) {
  primitives = {};
}

GeometryScope::~GeometryScope() {
  installed = std::move(saved_);
  primitives = {};
}

std::shared_ptr<const Node> shared_primitive(
    const std::string& key, const std::function<std::shared_ptr<const Node>()>& make) {
  if (auto it = primitives.nodes.find(key); it != primitives.nodes.end())
    if (auto node = it->second.lock()) return node;
  std::shared_ptr<const Node> node = make();
  primitives.nodes[key] = node;
  if (primitives.nodes.size() >= primitives.prune_at) {
    std::erase_if(primitives.nodes, [](const auto& entry) { return entry.second.expired(); });
    primitives.prune_at = std::max<std::size_t>(1024, 2 * primitives.nodes.size());
  }
  return node;
}

std::string primitive_key(const char* name, std::initializer_list<double> values) {
  std::string key = name;
  for (const double v : values) {
    char bytes[sizeof v];
    std::memcpy(bytes, &v, sizeof v);
    key.append(bytes, sizeof v);
  }
  return key;
}

Node::~Node() {
  if (account_) account_->used -= charged_;
}

void Node::charge(std::size_t bytes, const char* what) {
  if (!installed) return;
  GeometryMemory& g = *installed;
  std::size_t before = g.used.fetch_add(bytes);
  if (before + bytes > g.limit && g.reclaim) {
    g.used -= bytes;
    g.reclaim();
    before = g.used.fetch_add(bytes);
  }
  if (before + bytes > g.limit) {
    g.used -= bytes;
    auto mib = [](std::size_t b) {
      char text[32];
      const double m = static_cast<double>(b) / (1 << 20);
      std::snprintf(text, sizeof text, m >= 100 ? "%.0f" : "%.3g", m);
      return std::string(text);
    };
    fail(ErrorCode::Limit, "geometry memory limit of " + mib(g.limit) + " MiB reached: " + what +
                               " needs " + mib(bytes) + " MiB more, beside " + mib(before) +
                               " MiB held" + (g.hint.empty() ? "" : " (" + g.hint + ")"));
  }
  account_ = installed;
  charged_ = bytes;
}

BooleanNode::~BooleanNode() {
  release(operands_);
}

std::string MatrixNode::kind() const {
  std::size_t count = 1;
  const Shape* inner = &child_;
  while (const auto* m = dynamic_cast<const MatrixNode*>(&inner->node())) {
    ++count;
    inner = &m->child_;
  }
  if (count == 1) return "matrix of (" + child_.describe() + ")";
  return "matrix of (" + std::to_string(count - 1) + " more matrices of (" + inner->describe() +
         "))";
}

MatrixNode::~MatrixNode() {
  std::vector<Shape> child;
  child.push_back(std::move(child_));
  release(child);
}

BooleanNode::BooleanNode(BoolOp op, std::vector<Shape> operands)
    : op_(op), operands_(std::move(operands)) {
  if (operands_.empty()) fail(ErrorCode::InvalidArgument, "a boolean needs at least one shape");
  charge(sizeof(*this) + operands_.capacity() * sizeof(Shape), "this boolean");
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
std::vector<Shape> BooleanNode::flattened(bool pinched_open) const {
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
    std::optional<Solid> kept;
    if (inner && s.transform().is_identity() && !s.color() && s.name().empty())
      kept = inner->kept();
    const bool open = inner && s.transform().is_identity() && !s.color() && s.name().empty() &&
                      (!kept || (pinched_open && kept->pinch()));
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
  std::optional<Solid> result;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (!result_) {
      const std::string what = budget.progress ? kind() : std::string();
      budget.report(what, false);
      result_ =
          budget.engine == Budget::Engine::Plane ? evaluate_plane(budget) : evaluate_cgal(budget);
      evaluated_ = true;
      budget.report(what, true);
      // (A rough measure of what the result holds: a pace for the front
      // end's collector, not a limit.)
      if (GeometryMemory* g = account()) g->made += 128 * result_->triangles();
      let_go_below();
    }
    result = result_;
  }
  budget.check_triangles(result->triangles(), "the " + kind());
  return *std::move(result);
}

std::optional<Solid> BooleanNode::kept() const {
  // (Not locked when not evaluated: the node asking may be this one, which
  // holds the lock while it evaluates.)
  if (!evaluated_.load()) return std::nullopt;
  const std::lock_guard<std::mutex> lock(mutex_);
  return result_;
}

void BooleanNode::let_go_below() const {
  // Evaluated booleans below, through evaluated ones; a step of a chain
  // finds the steps before it whose shapes the script's garbage collector
  // has freed since (a few at most; the walk stops at 64 nodes, so a chain
  // the script still holds costs nothing much).
  std::vector<const BooleanNode*> todo{this};
  for (std::size_t visited = 0; !todo.empty() && visited < 64; ++visited) {
    const BooleanNode* n = todo.back();
    todo.pop_back();
    for (const Shape& s : n->operands_) {
      const auto* b = dynamic_cast<const BooleanNode*>(&s.node());
      if (!b || !b->evaluated_.load()) continue;
      todo.push_back(b);
      // Held by `n` alone, which has its result: no one can ask for b's
      // but through n, which does not ask again.
      if (s.node_.use_count() != 1 || !n->evaluated_.load()) continue;
      const std::lock_guard<std::mutex> lock(b->mutex_);
      b->evaluated_ = false;
      b->result_.reset();
    }
  }
}

namespace {

// The operands that are not repeats of an earlier one (the same node with
// the same record): union and intersection are idempotent. None when a
// difference subtracts its first operand again (the result is empty).
// (Looked up by hash: a union of 200,000 placed copies of one shared
// primitive would be 2·10^10 comparisons pairwise.)
struct SamePlacement {
  bool operator()(const Shape* a, const Shape* b) const {
    return &a->node() == &b->node() && a->transform() == b->transform();
  }
};
struct PlacementHash {
  std::size_t operator()(const Shape* s) const {
    std::size_t h = std::hash<const void*>()(&s->node());
    const Transform& t = s->transform();
    const Quat& q = t.rotation();
    for (const double v :
         {t.translation().x, t.translation().y, t.translation().z, t.scale().x, t.scale().y,
          t.scale().z, q.w, q.x, q.y, q.z, t.center().x, t.center().y, t.center().z})
      h = h * 1000003 ^ std::hash<double>()(v + 0.0);  // (+0.0: -0 and 0 are equal)
    return h;
  }
};

std::optional<std::vector<const Shape*>> distinct_operands(BoolOp op,
                                                           const std::vector<Shape>& operands) {
  std::vector<const Shape*> distinct;
  std::unordered_set<const Shape*, PlacementHash, SamePlacement> seen;
  for (const Shape& s : operands) {
    if (seen.insert(&s).second) {
      distinct.push_back(&s);
    } else if (op == BoolOp::Difference && SamePlacement()(&s, &operands.front())) {
      return std::nullopt;
    }
  }
  return distinct;
}

// What a placed copy of `m` holds (its vertices and triangles): the measure
// both engines count against Budget::max_geometry before they place copies.
std::size_t placed_bytes(const Mesh& m) {
  return m.vertices.size() * sizeof(Vec3) + m.triangles.size() * sizeof(Triangle);
}

}  // namespace

Solid BooleanNode::evaluate_cgal(const Budget& budget) const {
  const std::vector<Shape> operands = flattened(true);
  const auto distinct = distinct_operands(op_, operands);
  if (!distinct) return {};
  // The copies of primitives this boolean places (a moved primitive, or one
  // under matrices, becomes a solid of its own) are counted before one is
  // made, as the plane engine counts its leaves: a union of a million
  // placed spheres is refused at once. A nested boolean counts its own as
  // it starts (CGAL evaluates it first, on its own).
  std::size_t placed = 0;
  for (const Shape* s : *distinct) {
    const Shape* at = s;
    bool moved = !s->transform().is_identity();
    while (const auto* m = dynamic_cast<const MatrixNode*>(&at->node())) {
      at = &m->child_;
      moved = true;
    }
    if (const auto* leaf = dynamic_cast<const MeshNode*>(&at->node()); leaf && moved)
      placed += placed_bytes(leaf->unchecked_mesh());
  }
  budget.check_geometry(
      placed, "placing the " + std::to_string(distinct->size()) + " solids of the " + kind());
  // Operands (exact placements, nested booleans) are independent.
  std::vector<Solid> parts(distinct->size());
  parallel_for(
      parts.size(), [&](std::size_t i) { parts[i] = to_solid(*(*distinct)[i], budget); }, budget);
  switch (op_) {
    case BoolOp::Union:
      return unite_all(std::move(parts), budget);
    case BoolOp::Intersection:
      return intersect_all(std::move(parts), budget);
    case BoolOp::Difference: {
      const Solid first = parts.front();
      parts.erase(parts.begin());
      return subtract_all(first, std::move(parts), budget);
    }
  }
  return {};
}

// The plane engine takes a whole tree at once: booleans below booleans,
// through records and matrix nodes, become one expression whose leaves are
// the primitives placed by the product of the maps above them (an exact
// result of an earlier evaluation, unplaced, is a leaf as it is). Nothing is
// rounded between the levels; a boolean result placed by a record is
// computed again from its placed leaves.
class PlaneTree {
 public:
  explicit PlaneTree(const Budget& budget) : budget_(budget) {}

  Solid evaluate(const Node& root, const Mat4& map) {
    ex_.nodes.emplace_back();
    std::vector<Item> todo{{&root, map, 0, nullptr}};
    std::vector<Leaf> leaves;  // in the order they are met
    std::size_t placed = 0;    // bytes of the meshes they will place
    while (!todo.empty()) {
      const Item it = todo.back();
      todo.pop_back();
      budget_.check();
      if (const auto* b = dynamic_cast<const BooleanNode*>(it.node)) {
        if (it.map == identity_) {
          if (std::optional<Solid> kept = b->kept()) {
            leaves.push_back({it, nullptr, std::move(kept)});
            continue;
          }
        }
        const std::vector<Shape>& ops = shapes_.emplace_back(b->flattened(false));
        const auto distinct = distinct_operands(b->op_, ops);
        ex_.nodes[it.slot] = {
            false, 0, distinct ? b->op_ : BoolOp::Union, {}};  // empty: a union of none
        if (!distinct) continue;
        for (const Shape* s : *distinct) {
          const auto child = static_cast<std::uint32_t>(ex_.nodes.size());
          ex_.nodes.emplace_back();
          ex_.nodes[it.slot].children.push_back(child);
          todo.push_back({&s->node(), it.map * s->transform().matrix(), child, s});
        }
      } else if (const auto* mn = dynamic_cast<const MatrixNode*>(it.node)) {
        todo.push_back({&mn->child_.node(), it.map * mn->m_ * mn->child_.transform().matrix(),
                        it.slot, &mn->child_});
      } else {
        leaves.push_back({it, nullptr});
        const auto* mesh_node = dynamic_cast<const MeshNode*>(it.node);
        auto get = [&]() -> const Mesh& {
          if (mesh_node) return mesh_node->checked_mesh(budget_);
          return *(leaves.back().mesh = std::make_shared<const Mesh>(it.node->mesh(budget_)));
        };
        const Mesh& m = it.shape ? at_site(*it.shape, get) : get();
        if (!mesh_node || !(it.map == identity_)) placed += placed_bytes(m);
      }
    }
    // The placed copies are counted before one is made: a union of a
    // million placed spheres is refused at once, not after filling memory.
    budget_.check_geometry(
        placed, "placing the " + std::to_string(leaves.size()) + " solids of the " + root.kind());
    for (const Leaf& l : leaves) place(l);
    return plane::solid_of(plane::evaluate(ops_, ex_, budget_));
  }

 private:
  struct Item {
    const Node* node;
    Mat4 map;
    std::uint32_t slot;
    const Shape* shape;  // the shape the node came from (for messages), or null
  };
  struct Leaf {
    Item item;
    std::shared_ptr<const Mesh> mesh;  // the mesh of a node that is not a MeshNode
    std::optional<Solid> result;       // of an evaluated boolean
  };

  void leaf(std::uint32_t slot, const plane::Operand& op) {
    ex_.nodes[slot] = {true, static_cast<std::uint32_t>(ops_.size()), BoolOp::Union, {}};
    ops_.push_back(op);
  }

  // Makes the operand of one leaf met by evaluate().
  void place(const Leaf& l) {
    const Item& it = l.item;
    if (l.result) {
      leaf(it.slot, plane::operand_of(*l.result));  // evaluated, unplaced
      return;
    }
    const auto* mesh_node = dynamic_cast<const MeshNode*>(it.node);
    const Mesh& m = mesh_node ? mesh_node->checked_mesh(budget_) : *l.mesh;
    meshes_.push_back(it.map == identity_ ? m : transformed(m, it.map));
    const PlanarFaces* faces = nullptr;
    // Planes are snapped for a turned primitive (its faces would bend
    // if its corners were); a moved one keeps its corners' snapping,
    // which puts corners it shares with other shapes on one grid point,
    // and its faces stay planar: each is one polygon.
    const bool moved = it.map.axis_aligned();
    if (mesh_node && !mesh_node->planar_faces().empty()) {
      // A mirror reverses every face, as it reverses the triangles.
      if (it.map.determinant3() < 0) {
        PlanarFaces& r = faces_.emplace_back(mesh_node->planar_faces());
        for (auto& f : r) std::reverse(f.begin(), f.end());
        faces = &r;
      } else {
        faces = &mesh_node->planar_faces();
      }
    }
    leaf(it.slot, {&meshes_.back(), nullptr, nullptr, faces, moved});
  }

  const Mat4 identity_ = Mat4::identity();
  const Budget& budget_;
  plane::Expression ex_;
  std::vector<plane::Operand> ops_;
  std::deque<Mesh> meshes_;                // the placed leaves (stable addresses)
  std::deque<std::vector<Shape>> shapes_;  // the flattened operands
  std::deque<PlanarFaces> faces_;          // mirrored faces
};

Solid BooleanNode::evaluate_plane(const Budget& budget) const {
  try {
    return PlaneTree(budget).evaluate(*this, Mat4::identity());
  } catch (const plane::Unsupported& e) {
    note_fallback(budget, "the " + kind(), e.what());
    return evaluate_cgal(with_cgal(budget));
  }
}

Mesh MatrixNode::mesh(const Budget& budget) const {
  return transformed(to_mesh(child_, budget), m_);
}
Polygon2 MatrixNode::polygon(const Budget& budget) const {
  return transformed(to_polygon(child_, budget), m_);
}

Solid MatrixNode::solid(const Budget& budget) const {
  std::call_once(once_, [&] {
    if (budget.engine == Budget::Engine::Plane && child_.dim() == Dim::Three) {
      try {
        solid_ = PlaneTree(budget).evaluate(*this, Mat4::identity());
        return;
      } catch (const plane::Unsupported& e) {
        note_fallback(budget, kind(), e.what());
      }
    }
    solid_ = to_solid(child_, with_cgal(budget)).transformed(m_);
  });
  return *solid_;
}

}  // namespace versor
