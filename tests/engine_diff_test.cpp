// The plane-based engine against CGAL's corefinement (the oracle) on random
// cases from engine_cases.h: boxes at whole coordinates (volumes must agree
// exactly), turned cubes, spheres, cylinders and cones, touching and
// identical operands, coplanar stacks, nested chains and n-ary sets. Both
// engines take the same double meshes; the plane engine snaps them to its
// grid, so on other inputs the volumes may differ by what snapping moves
// (under 2^-25 of the model's extent per coordinate).
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "engine_compare.h"

namespace versor {
namespace {

using test::CaseMaker;
using test::EngineCase;
using test::diff::disagreement;

TEST(EngineDiff, AgreesWithCgalOnRandomCases) {
  const int cases = 2000;
  int skipped = 0, failed = 0;
  // VERSOR_ENGINE_CASE=N runs case N alone and writes both results to
  // /tmp/case-N-{plane,cgal}.off (for debugging).
  const char* one = std::getenv("VERSOR_ENGINE_CASE");
  for (int i = one ? std::atoi(one) : 0; i < (one ? std::atoi(one) + 1 : cases); ++i) {
    test::CaseMaker maker(1000 + static_cast<std::uint64_t>(i));
    const EngineCase c = maker.make();
    bool skip = false;
    const std::string d = disagreement(c, &skip);
    skipped += skip;
    if (!d.empty()) {
      ++failed;
      ADD_FAILURE() << "case " << i << " (" << c.family << "): " << d << "\n" << c.lua();
      if (failed > 10) break;
    }
  }
  // Random boxes at whole coordinates often touch along edges, where no
  // closed 2-manifold exists (both engines refuse); CGAL also fails on some
  // that the plane engine solves (an order of pairwise unions through a
  // non-manifold state). Most cases still compare.
  if (!one) {
    EXPECT_LT(skipped, cases / 5);
  }
  RecordProperty("skipped", skipped);
}

}  // namespace
}  // namespace versor
