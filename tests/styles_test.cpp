// The origin paper's three styles — explicit matrices, the implicit matrix
// stack, object records — give the same records for the same steps, and all
// match the 4×4 product built independently here.
#include <versor/affine.h>
#include <versor/eval.h>
#include <versor/shape.h>

#include "support.h"

namespace versor {
namespace {

using test::near;

struct RandomStep {
  Step step;
  Mat4 reference;  // the same step as an independent matrix
};

RandomStep random_step(test::Random& rnd) {
  switch (rnd.integer(0, 9)) {
    case 0:
    case 1:
    case 2: {
      const Vec3 v = rnd.point();
      return {Step::translate(v), test::translation(v)};
    }
    case 3:
    case 4:
    case 5:
    case 6: {
      const Vec3 axis = rnd.unit();
      const double a = rnd.angle();
      return {Step::rotate(Quat::from_axis_angle(axis, a)), test::rodrigues(axis, a)};
    }
    case 7:
    case 8: {
      const double k = rnd.uniform(0.5, 2);
      return {Step::scale({k, k, k}), test::scaling({k, k, k})};
    }
    default: {  // non-uniform: a shear once rotated, so the shape gets wrapped
      const Vec3 k{rnd.uniform(0.5, 2), rnd.uniform(0.5, 2), rnd.uniform(0.5, 2)};
      return {Step::scale(k), test::scaling(k)};
    }
  }
}

// The stack's own calls, as a script would make them.
void stack_call(MatrixStack& stack, const Step& s) {
  switch (s.kind) {
    case Step::Kind::Translate:
      stack.translate(s.offset);
      break;
    case Step::Kind::Rotate:
      stack.rotate(s.rotation);
      break;
    case Step::Kind::Scale:
      stack.scale(s.factors);
      break;
    case Step::Kind::Matrix:
      stack.multiply(Affine(s));
      break;
  }
}

// The object style's own methods; world-frame scales have no method and are
// the OpenSCAD-style step scale(v, s).
Shape object_call(const Shape& s, const Step& step) {
  switch (step.kind) {
    case Step::Kind::Translate:
      return s.translated(step.offset);
    case Step::Kind::Rotate:
      return s.rotated_about(step.rotation, step.pivot);
    default:
      return s.then(step);
  }
}

TEST(Styles, ThreeStylesGiveIdenticalRecordsOnRandomSequences) {
  test::Random rnd(30);
  const Shape base = Shape::cube({1, 2, 3});
  const Mesh base_mesh = to_mesh(base);
  int plain = 0, wrapped = 0;
  for (int seq = 0; seq < 1500; ++seq) {
    const int n = rnd.integer(1, 8);
    std::vector<RandomStep> steps;
    for (int i = 0; i < n; ++i) steps.push_back(random_step(rnd));

    Mat4 reference;       // independent: product of reference matrices
    Shape object = base;  // style 3: one record step after another
    Affine explicit_m;    // style 1: m = step_n * ... * step_1
    for (const RandomStep& s : steps) {
      reference = s.reference * reference;
      object = object_call(object, s.step);
      explicit_m = Affine(s.step) * explicit_m;
    }
    MatrixStack stack;  // style 2: the last call acts first, as in OpenGL
    stack.push();
    for (auto it = steps.rbegin(); it != steps.rend(); ++it) stack_call(stack, it->step);
    const Shape from_stack = base.placed(stack.current());
    stack.pop();
    const Shape from_matrix = base.placed(explicit_m);

    EXPECT_TRUE(near(explicit_m.matrix(), reference, 1e-9));
    ASSERT_TRUE(near(stack.current().matrix(), Mat4::identity(), 0));  // popped

    // Bit-identical records (or, where a step was wrapped, identical meshes).
    EXPECT_EQ(from_matrix.transform(), object.transform()) << seq;
    EXPECT_EQ(from_stack.transform(), object.transform()) << seq;
    const Mesh a = to_mesh(object), b = to_mesh(from_matrix), c = to_mesh(from_stack);
    ASSERT_EQ(a.vertices.size(), base_mesh.vertices.size());
    for (std::size_t v = 0; v < a.vertices.size(); ++v) {
      EXPECT_EQ(a.vertices[v], b.vertices[v]);
      EXPECT_EQ(a.vertices[v], c.vertices[v]);
      EXPECT_TRUE(near(a.vertices[v], reference.apply_point(base_mesh.vertices[v]), 1e-9));
    }
    if (object.kind().starts_with("matrix")) {
      ++wrapped;
    } else {
      ++plain;
      EXPECT_TRUE(near(object.transform().matrix(), reference, 1e-9));
    }
  }
  // Both paths were exercised.
  EXPECT_GT(plain, 1000);
  EXPECT_GT(wrapped, 50);
}

TEST(Styles, WrappedShapeKeepsItsOwnRecordAndStartsAFreshOne) {
  const Shape s = Shape::cube({1, 1, 1}).rotated(Quat::from_axis_angle({0, 0, 1}, 30));
  const Shape sheared = s.then(Step::scale({2, 1, 1}));
  EXPECT_TRUE(
      sheared.kind().starts_with("matrix of (cube 1×1×1 @ t=(0, 0, 0) rot 30° about (0, 0, 1))"));
  EXPECT_TRUE(sheared.transform().is_identity());
  // The next rotation is a record again, on the wrapper.
  const Shape spun = sheared.rotated(Quat::from_axis_angle({1, 0, 0}, 90));
  EXPECT_NEAR(spun.transform().axis_angle().degrees, 90, 1e-12);
  EXPECT_NEAR(volume(to_mesh(spun)), 2, 1e-12);
}

TEST(Styles, LongProductsKeepOnlyTheMatrix) {
  Affine a;
  const Affine step(Step::rotate(Quat::from_axis_angle({0, 0, 1}, 1)));
  for (std::size_t i = 0; i < Affine::kMaxSteps + 10; ++i) a = step * a;
  EXPECT_LE(a.steps().size(), Affine::kMaxSteps);
  // Still the same map, and still absorbed into a record (it is a rotation).
  const Shape s = Shape::cube({1, 1, 1}).placed(a);
  EXPECT_FALSE(s.kind().starts_with("matrix"));
  // 1034 turns of 1° = 314° about z = 46° about -z.
  EXPECT_NEAR(s.transform().axis_angle().degrees, 46, 1e-9);
  EXPECT_TRUE(near(s.transform().axis_angle().axis, {0, 0, -1}, 1e-12));
}

}  // namespace
}  // namespace versor
