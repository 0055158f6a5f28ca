#include <versor/error.h>
#include <versor/export.h>
#include <versor/io.h>

#include <map>
#include <tuple>

namespace versor {
namespace {

Vec3 rounded(Vec3 v, Precision p) {
  if (p == Precision::Double) return v;
  return {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)};
}

std::string precision_name(Precision p) {
  return p == Precision::Float ? "float" : "double";
}

}  // namespace

void check_printable(const Mesh& input, Precision precision) {
  if (input.triangles.empty())
    fail(ErrorCode::Geometry, "nothing to write: the mesh has no triangles");
  Mesh m = input;
  for (Vec3& v : m.vertices) v = rounded(v, precision);

  const ManifoldReport topo = check_manifold(m);
  if (!topo.ok()) fail(ErrorCode::Geometry, "mesh is not a closed 2-manifold: " + topo.describe());

  // Two vertices that rounding puts on one point are welded by any reader,
  // which changes the topology that was just checked.
  std::map<std::tuple<double, double, double>, std::uint32_t> seen;
  for (std::uint32_t i = 0; i < m.vertices.size(); ++i) {
    const Vec3 v = m.vertices[i];
    const auto [it, fresh] = seen.emplace(std::tuple{v.x, v.y, v.z}, i);
    if (!fresh) {
      fail(ErrorCode::Geometry, "rounding to " + precision_name(precision) + " merges vertices " +
                                    std::to_string(it->second) + " and " + std::to_string(i) +
                                    " at " + to_string(v));
    }
  }

  std::size_t degenerate = 0;
  Vec3 sample{};
  for (const Triangle& t : m.triangles) {
    const Vec3 a = m.vertices[t[0]];
    if (cross(m.vertices[t[1]] - a, m.vertices[t[2]] - a) == Vec3{}) {
      if (degenerate++ == 0) sample = a;
    }
  }
  if (degenerate > 0) {
    fail(ErrorCode::Geometry, std::to_string(degenerate) +
                                  " zero-area triangles after rounding to " +
                                  precision_name(precision) + ", first near " + to_string(sample));
  }

  const double v = volume(m);
  if (!(v > 0)) {
    fail(ErrorCode::Geometry, "mesh is inside out or flat (volume " + format_number(v) + ")");
  }
}

void export_stl(const std::filesystem::path& path, const Mesh& m) {
  check_printable(m, Precision::Float);
  write_file_atomically(path, [&](std::ostream& out) { write_stl_binary(out, m); });
}

}  // namespace versor
