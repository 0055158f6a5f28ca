// The evaluation budget (versor/budget.h): a passed deadline, a stop request
// and the triangle limit each stop kernel work with Error(Limit) and the
// front end's message; the default budget limits nothing.
#include <gtest/gtest.h>

#include <stop_token>
#include <string>
#include <vector>

#include <versor/budget.h>
#include <versor/csg.h>
#include <versor/error.h>
#include <versor/eval.h>
#include <versor/geometry.h>
#include <versor/shape.h>

namespace versor {
namespace {

// The message of the Error(Limit) that f throws, or "" if it throws none.
template <class F>
std::string limit_message(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Limit) << e.what();
    return e.what();
  }
  return {};
}

std::vector<Solid> row_of_spheres(int n) {
  std::vector<Solid> s;
  for (int i = 0; i < n; ++i)
    s.push_back(
        Solid::from_mesh(transformed(sphere_mesh(1, 12), Mat4::translation({i * 0.5, 0, 0}))));
  return s;
}

TEST(Budget, DefaultLimitsNothing) {
  const Budget none;
  EXPECT_NO_THROW(none.check());
  EXPECT_NO_THROW(none.check_triangles(std::size_t{1} << 40, "a solid"));
  EXPECT_NO_THROW(Budget::seconds_from_now(1e300).check());  // no overflow: no deadline
  EXPECT_EQ(Budget::seconds_from_now(1e300).deadline, Budget::Clock::time_point::max());
}

TEST(Budget, PassedDeadlineStopsABooleanPlan) {
  Budget b = Budget::seconds_from_now(-1, "time limit of 0 s reached (raise it with --flag)");
  EXPECT_EQ(limit_message([&] { b.check(); }), "time limit of 0 s reached (raise it with --flag)");
  EXPECT_EQ(limit_message([&] { unite_all(row_of_spheres(4), b); }),
            "time limit of 0 s reached (raise it with --flag)");
  b.deadline_message.clear();
  EXPECT_EQ(limit_message([&] { b.check(); }), "time limit reached");
}

TEST(Budget, StopRequestStopsEvaluation) {
  std::stop_source source;
  Budget b;
  b.stop = source.get_token();
  b.stop_message = "cancelled by the user";
  Shape u =
      Shape::boolean(BoolOp::Union, {Shape::sphere(1), Shape::sphere(1).translated({1, 0, 0})});
  source.request_stop();
  EXPECT_EQ(limit_message([&] { to_mesh(u, b); }), "cancelled by the user");
  // The node was not evaluated: without the stop it still can be.
  EXPECT_GT(volume(to_mesh(u)), 4.0);
}

// Cutting a large result of the plane engine into triangles takes seconds;
// the deadline holds there too. The union is evaluated first with no limit,
// so only the cut is left to stop.
TEST(Budget, CuttingAResultIntoTrianglesStopsAtTheDeadline) {
  const Shape u =
      Shape::boolean(BoolOp::Union, {Shape::sphere(1), Shape::sphere(1).translated({1, 0, 0})});
  ASSERT_NO_THROW(to_solid(u));
  const Budget past = Budget::seconds_from_now(-1, "time limit of 0 s reached");
  EXPECT_EQ(limit_message([&] { to_mesh(u, past); }), "time limit of 0 s reached");
  EXPECT_GT(volume(to_mesh(u)), 4.0);  // the result itself stays
}

TEST(Budget, TriangleLimitNamesTheSolid) {
  Budget b;
  b.max_triangles = 100;
  b.triangles_hint = "raise it with --max-triangles";
  const Shape u = Shape::boolean(
      BoolOp::Union, {Shape::cube({1, 1, 1}), Shape::sphere(1, {.fn = 16}).translated({2, 0, 0})});
  const std::string m = limit_message([&] { to_mesh(u, b); });
  EXPECT_EQ(m.rfind("triangle limit of 100 reached: the union of 2 has ", 0), 0u) << m;
  EXPECT_NE(m.find(" triangles (raise it with --max-triangles)"), std::string::npos) << m;
  EXPECT_NO_THROW(to_mesh(u));  // the result is kept; only this budget refuses it
}

}  // namespace
}  // namespace versor
