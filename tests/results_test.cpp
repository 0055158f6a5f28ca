// What an evaluated boolean keeps: its result while anyone could ask for it
// again, and not once only an evaluated boolean holds it (model/node.h).
#include <versor/csg.h>
#include <versor/eval.h>
#include <versor/geometry.h>
#include <versor/shape.h>

#include <vector>

#include "model/node.h"
#include "script.h"
#include "support.h"

namespace versor {
namespace {

Shape box(Vec3 size, Vec3 at) {
  return Shape::cube(size).translated(at);
}

const BooleanNode& boolean_of(const Shape& s) {
  return dynamic_cast<const BooleanNode&>(s.node());
}

// A 20-cube cut by `n` posts 2×2 across it (each 80 of volume), one step at
// a time, each step evaluated before the next, as a script's
// `s = s - post; s:volume()` does (s: the cube, then the last step). The
// steps' nodes, in order.
std::vector<const BooleanNode*> chain(Shape& s, int n, const Budget& budget = {}) {
  std::vector<const BooleanNode*> steps;
  for (int i = 0; i < n; ++i) {
    s = Shape::boolean(BoolOp::Difference, {s, box({2, 2, 40}, {2.0 + 4 * i, 5, -10})});
    EXPECT_DOUBLE_EQ(volume_of(s, budget), 8000 - 80 * (i + 1));
    steps.push_back(&boolean_of(s));
  }
  return steps;
}

TEST(Results, AStepOfAChainHeldOnlyByTheNextStepIsLetGo) {
  for (const auto engine : {Budget::Engine::Plane, Budget::Engine::Cgal}) {
    Budget budget;
    budget.engine = engine;
    Shape s = box({20, 20, 20}, {0, 0, 0});
    const std::vector<const BooleanNode*> steps = chain(s, 4, budget);
    // (The nodes stay alive: each step holds the one before it.)
    for (int i = 0; i < 3; ++i) EXPECT_FALSE(steps[i]->kept()) << "step " << i;
    EXPECT_TRUE(steps[3]->kept());
  }
}

TEST(Results, AStepAShapeStillHoldsKeepsItsResult) {
  Shape s = box({20, 20, 20}, {0, 0, 0});
  chain(s, 2);
  const Shape held = s;
  const Shape next = Shape::boolean(BoolOp::Difference, {s, box({2, 2, 40}, {14, 5, -10})});
  EXPECT_DOUBLE_EQ(volume_of(next), 8000 - 3 * 80);
  EXPECT_TRUE(boolean_of(held).kept());
  EXPECT_DOUBLE_EQ(volume_of(held), 8000 - 2 * 80);
}

TEST(Results, AResultLetGoIsComputedAgainWhenAskedFor) {
  Shape s = box({20, 20, 20}, {0, 0, 0});
  const std::vector<const BooleanNode*> steps = chain(s, 4);
  ASSERT_FALSE(steps[1]->kept());
  // Asked for through the step that holds it (as a boolean's evaluation
  // asks when it falls back to CGAL): the same solid again.
  EXPECT_DOUBLE_EQ(volume(steps[1]->solid(Budget{}).to_mesh()), 8000 - 2 * 80);
  EXPECT_TRUE(steps[1]->kept());
  // A placed copy of the last step is computed from the leaves below it,
  // through the steps let go.
  const Mesh moved = to_mesh(s.translated({100, 0, 0}));
  EXPECT_DOUBLE_EQ(volume(moved), 8000 - 4 * 80);
  EXPECT_DOUBLE_EQ(bounds(moved).min.x, 100);
  EXPECT_EQ(genus(moved), 4);
  // And a boolean taking it unplaced uses its result.
  EXPECT_DOUBLE_EQ(volume_of(Shape::boolean(BoolOp::Union, {s, box({10, 10, 10}, {30, 0, 0})})),
                   8000 - 4 * 80 + 1000);
}

// A script's chain, each step evaluated, the earlier steps dropped by the
// script: Lua frees their shapes soon (its collector is paced by the
// results evaluated, lua/script.cpp), and the steps let go of theirs.
TEST(Results, AScriptsChainLetsGoOfTheStepsItDropped) {
  const test::TempDir dir;
  test::write_file(dir / "chain.lua", R"(
local s = cube{20, 20, 20}
for i = 0, 29 do
  s = s - cylinder{r = 0.2, h = 40, fn = 64}:translate(0.5 + 0.6 * i, 5, -10)
  s:volume()
end
return s
)");
  lua::ScriptOptions o;
  o.script = dir / "chain.lua";
  const lua::ScriptResult r = lua::run_script(o);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.shapes.size(), 1u);
  int steps = 0, kept = 0;
  for (const Shape* at = &r.shapes[0].shape;;) {
    const auto* b = dynamic_cast<const BooleanNode*>(&at->node());
    if (!b) break;
    ++steps;
    kept += b->kept().has_value();
    at = &b->operands().front();
  }
  EXPECT_EQ(steps, 30);
  EXPECT_GE(kept, 1);  // the last step, which the script returned
  EXPECT_LE(kept, 3) << "of " << steps << " steps";
}

}  // namespace
}  // namespace versor
