// Measures of a mesh and their comparison with a reference (regress.h). The
// Hausdorff distance, which needs CGAL, is in distance_cgal.cpp.
#include <versor/regress.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>

#include <versor/error.h>

namespace versor {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

std::string printf_string(const char* format, double a, double b = 0, double c = 0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, format, a, b, c);
  return buf;
}

// |actual - reference| / |reference|; a reference of 0 must stay 0.
double relative_change(double reference, double actual) {
  if (reference == actual) return 0;
  if (reference == 0) return kInfinity;
  return std::fabs(actual - reference) / std::fabs(reference);
}

Check relative_check(const char* name, double reference, double actual, double tolerance) {
  Check c{name};
  c.amount = relative_change(reference, actual);
  c.limit = tolerance;
  c.pass = c.amount <= tolerance;
  const double percent =
      reference == 0 ? kInfinity : 100 * (actual - reference) / std::fabs(reference);
  c.detail = format_number(actual) + " vs reference " + format_number(reference) +
             printf_string(" (%+.3g %%, tolerance %g relative)", percent, tolerance);
  return c;
}

std::string box_string(const Box& b) {
  return b.empty ? "empty" : to_string(b.min) + " to " + to_string(b.max);
}

Check bounds_check(const Box& reference, const Box& actual, double tolerance) {
  Check c{"bounds"};
  c.limit = tolerance;
  if (reference.empty || actual.empty) {
    c.amount = reference.empty == actual.empty ? 0 : kInfinity;
  } else {
    for (int i = 0; i < 3; ++i) {
      c.amount = std::max({c.amount, std::fabs(actual.min[i] - reference.min[i]),
                           std::fabs(actual.max[i] - reference.max[i])});
    }
  }
  c.pass = c.amount <= tolerance;
  c.detail = box_string(actual) + " vs reference " + box_string(reference) + " (moved " +
             format_number(c.amount) + ", tolerance " + format_number(tolerance) + ")";
  return c;
}

Check triangle_check(std::size_t reference, std::size_t actual, double band) {
  Check c{"triangles"};
  const double r = static_cast<double>(reference), a = static_cast<double>(actual);
  c.amount = std::fabs(a - r);
  c.limit = band * r;
  c.pass = c.amount <= c.limit;
  c.detail = std::to_string(actual) + " vs reference " + std::to_string(reference) +
             printf_string(" (%+.0f, band ±%g = %g %%)", a - r, c.limit, 100 * band);
  return c;
}

std::string genus_string(const std::optional<int>& g) {
  return g ? std::to_string(*g) : "none (not a closed 2-manifold)";
}

}  // namespace

MeshMeasures measure(const Mesh& m) {
  MeshMeasures r;
  r.volume = volume(m);
  r.area = area(m);
  r.bounds = bounds(m);
  r.triangles = m.triangles.size();
  r.manifold = check_manifold(m).ok();
  if (r.manifold) r.genus = genus(m);
  return r;
}

void validate(const Tolerance& t) {
  const std::pair<const char*, double> fields[] = {{"volume", t.volume},
                                                   {"area", t.area},
                                                   {"bounds", t.bounds},
                                                   {"triangles", t.triangles},
                                                   {"hausdorff", t.hausdorff}};
  for (const auto& [name, value] : fields) {
    if (!(value >= 0) || std::isinf(value)) {
      fail(ErrorCode::InvalidArgument, std::string("tolerance ") + name +
                                           " must be a finite number >= 0, got " +
                                           format_number(value));
    }
  }
}

bool Comparison::ok() const {
  return std::all_of(checks.begin(), checks.end(), [](const Check& c) { return c.pass; });
}

std::string Comparison::describe_failures() const {
  std::string s;
  for (const Check& c : checks) {
    if (c.pass) continue;
    if (!s.empty()) s += "; ";
    s += c.measure + " " + c.detail;
  }
  return s;
}

Comparison compare(const Mesh& reference, const Mesh& actual, const Tolerance& tolerance,
                   const Budget& budget) {
  const MeshMeasures r = measure(reference), a = measure(actual);
  Comparison out;
  out.checks.push_back(relative_check("volume", r.volume, a.volume, tolerance.volume));
  out.checks.push_back(relative_check("area", r.area, a.area, tolerance.area));
  out.checks.push_back(bounds_check(r.bounds, a.bounds, tolerance.bounds));
  out.checks.push_back(triangle_check(r.triangles, a.triangles, tolerance.triangles));

  Check genus_check{"genus"};
  genus_check.pass = r.genus == a.genus;
  genus_check.amount =
      r.genus && a.genus ? std::fabs(*a.genus - *r.genus) : (genus_check.pass ? 0 : kInfinity);
  genus_check.detail = genus_string(a.genus) + " vs reference " + genus_string(r.genus);
  out.checks.push_back(genus_check);

  Check manifold_check{"manifold"};
  manifold_check.pass = r.manifold == a.manifold;
  manifold_check.amount = manifold_check.pass ? 0 : 1;
  auto yes_no = [](bool b) {
    return std::string(b ? "closed 2-manifold" : "not a closed 2-manifold");
  };
  manifold_check.detail = yes_no(a.manifold) + " vs reference " + yes_no(r.manifold);
  out.checks.push_back(manifold_check);

  Check distance_check{"hausdorff"};
  const bool same =
      reference.vertices == actual.vertices && reference.triangles == actual.triangles;
  const Distance d = same ? Distance{} : hausdorff_distance(reference, actual, budget);
  distance_check.amount = d.value;
  distance_check.limit = tolerance.hausdorff;
  distance_check.pass = d.value <= tolerance.hausdorff;
  distance_check.detail = "distance " + format_number(d.value) + " near " + to_string(d.where) +
                          " (tolerance " + format_number(tolerance.hausdorff) + ")";
  out.checks.push_back(distance_check);
  return out;
}

namespace {

// Shortest text that reads back to the same double: 999.5, 1000.0000001.
std::string exact(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string exact(Vec3 v) {
  return "(" + exact(v.x) + ", " + exact(v.y) + ", " + exact(v.z) + ")";
}

}  // namespace

double default_tolerance(double expected) {
  return 1e-9 * std::fmax(1, std::fabs(expected));
}

std::string expect_near(const std::string& measure, double got, double want, double tol) {
  if (std::fabs(got - want) <= tol) return {};
  return measure + " " + exact(got) + ", expected " + exact(want) + " ± " + format_number(tol);
}

std::string expect_bounds(const Box& got, Vec3 want_min, Vec3 want_max, double tol) {
  bool ok = !got.empty;
  for (int i = 0; i < 3 && ok; ++i) {
    ok = std::fabs(got.min[i] - want_min[i]) <= tol && std::fabs(got.max[i] - want_max[i]) <= tol;
  }
  if (ok) return {};
  return "bounds " + (got.empty ? std::string("empty") : exact(got.min) + " to " + exact(got.max)) +
         ", expected " + exact(want_min) + " to " + exact(want_max) + " ± " + format_number(tol);
}

std::string expect_manifold(const Mesh& m) {
  const ManifoldReport r = check_manifold(m);
  if (r.ok()) return {};
  return "manifold, but the mesh is not a closed 2-manifold: " + r.describe();
}

std::string expect_genus(const MeshMeasures& m, int want) {
  if (!m.genus) {
    return "genus " + std::to_string(want) + ", but the mesh is not a closed 2-manifold";
  }
  if (*m.genus == want) return {};
  return "genus " + std::to_string(*m.genus) + ", expected " + std::to_string(want);
}

std::string expect_triangles(std::size_t got, std::size_t lo, std::size_t hi) {
  if (got >= lo && got <= hi) return {};
  return "triangles " + std::to_string(got) + ", expected " + std::to_string(lo) +
         (lo == hi ? "" : " to " + std::to_string(hi));
}

}  // namespace versor
