// Geometric regression checks: the measures of a mesh, and the comparison of
// a mesh with a reference mesh within tolerances (never byte for byte).
//
// Used by `versor test`, which keeps one reference mesh per script (OFF with
// %.17g coordinates, so a reference reads back to the very doubles written).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <versor/budget.h>
#include <versor/mesh.h>

namespace versor {

// What a regression test compares.
struct MeshMeasures {
  double volume = 0;  // signed, as volume()
  double area = 0;
  Box bounds;
  std::size_t triangles = 0;
  bool manifold = false;     // check_manifold(m).ok()
  std::optional<int> genus;  // only for a closed 2-manifold
};
MeshMeasures measure(const Mesh& m);

// Tolerances of compare(). The defaults are tight: a kernel change that keeps
// the geometry (another triangulation of the same surface, rounding noise)
// passes, anything a person could see on a print fails. A script loosens
// them with tolerance{...}.
struct Tolerance {
  double volume = 1e-6;     // relative: |actual - reference| <= volume · |reference|
  double area = 1e-6;       // relative, as volume
  double bounds = 1e-6;     // absolute, in model units, for each of the 6 box coordinates
  double triangles = 0.05;  // a band, as a fraction of the reference count: ±5 %
  double hausdorff = 1e-6;  // absolute, in model units: the symmetric distance (below)
  // Genus and manifoldness have no tolerance: they must be equal.
};
// Error(InvalidArgument) naming the first tolerance that is not a number >= 0.
void validate(const Tolerance& t);

// One measure's outcome. `amount` is what was compared with `limit`: the
// relative change for volume and area, the largest coordinate change for
// bounds, the change in triangles for the band, the distance for Hausdorff.
struct Check {
  std::string measure;  // "volume", "area", "bounds", "triangles", "genus", "manifold", "hausdorff"
  bool pass = true;
  double amount = 0;
  double limit = 0;
  std::string detail;  // "1020.5 vs reference 1000 (+2.05 %, tolerance 1e-06 relative)"
};

struct Comparison {
  std::vector<Check> checks;  // in the order of the measures above
  bool ok() const;
  // The failing checks, "volume 1020.5 vs reference 1000 (...); genus ...";
  // "" when ok.
  std::string describe_failures() const;
};

// Compares every measure of `actual` with `reference`.
//
// The Hausdorff distance is symmetric: the larger of the farthest distance
// from a point of one mesh to the other mesh, both ways. Distances to the
// other mesh are exact (point-triangle, CGAL AABB tree); the points are every
// vertex, every edge midpoint and triangle centroid, and a barycentric grid
// on the larger triangles (about 20,000 points a mesh), so the figure is a
// lower bound that is exact wherever the meshes differ at a vertex. Two
// meshes with identical vertex and triangle lists are at distance 0 without
// any sampling. An empty mesh is at infinite distance from a non-empty one.
// The distance queries check the budget every few thousand samples (large
// meshes take seconds): Error(Limit).
Comparison compare(const Mesh& reference, const Mesh& actual, const Tolerance& tolerance = {},
                   const Budget& budget = {});

// The sampled symmetric Hausdorff distance described above, and where the
// largest distance was found (a point of one mesh).
struct Distance {
  double value = 0;
  Vec3 where{};
};
Distance hausdorff_distance(const Mesh& a, const Mesh& b, const Budget& budget = {});

// ---- expectations: checks a script states (expect() in Lua) -------------------
//
// Each returns "" when the check holds, else what failed, with the measured
// value in its shortest exact form: "volume 999.5, expected 1000 ± 1e-06".

// The tolerance of a check that gives none: one part in 10^9 of the expected
// magnitude, and at least 1e-9.
double default_tolerance(double expected);
// |got - want| <= tol; `measure` names it ("volume").
std::string expect_near(const std::string& measure, double got, double want, double tol);
// Every coordinate of the box within tol of want's; an empty box never is.
std::string expect_bounds(const Box& got, Vec3 want_min, Vec3 want_max, double tol);
std::string expect_manifold(const Mesh& m);
std::string expect_genus(const MeshMeasures& m, int want);
std::string expect_triangles(std::size_t got, std::size_t lo, std::size_t hi);

}  // namespace versor
