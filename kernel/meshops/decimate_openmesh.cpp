// Quadric edge-collapse decimation with OpenMesh's Decimater.
#include <versor/error.h>
#include <versor/meshops.h>

// The mesh types first: OpenMesh's tools need them declared.
#include "meshops/openmesh_mesh.h"

#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModNormalFlippingT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>
#include <OpenMesh/Tools/Decimater/Observer.hh>

#include <cmath>
#include <cstddef>

namespace versor {

namespace {

// Stops the decimater (at a consistent state) once the budget is spent;
// decimate() then throws the budget's error.
class BudgetObserver final : public OpenMesh::Decimater::Observer {
 public:
  explicit BudgetObserver(const Budget& budget) : Observer(1000), budget_(budget) {}
  void notify(std::size_t) override {}
  bool abort() const override {
    try {
      budget_.check();
      return false;
    } catch (const Error&) {
      return true;
    }
  }

 private:
  const Budget& budget_;
};

}  // namespace

Mesh decimate(const Mesh& m, const Decimate& options, const Budget& budget) {
  const bool by_faces = options.faces > 0, by_ratio = options.ratio != 0;
  if (by_faces == by_ratio) {
    fail(ErrorCode::InvalidArgument, "decimate: give exactly one of faces and ratio");
  }
  if (by_ratio && !(options.ratio > 0 && options.ratio <= 1)) {
    fail(ErrorCode::InvalidArgument,
         "decimate: ratio must be in (0, 1], got " + format_number(options.ratio));
  }
  if (!(options.max_error > 0)) {
    fail(ErrorCode::InvalidArgument,
         "decimate: max_error must be > 0, got " + format_number(options.max_error));
  }
  if (!(options.max_normal_deviation > 0 && options.max_normal_deviation <= 180)) {
    fail(ErrorCode::InvalidArgument, "decimate: max_normal_deviation must be in (0, 180] degrees");
  }
  meshops_detail::require_closed_manifold(m, "decimate");
  const std::size_t target =
      by_faces ? options.faces
               : static_cast<std::size_t>(
                     std::llround(options.ratio * static_cast<double>(m.triangles.size())));
  // The smallest closed surface, a tetrahedron, has 4 faces.
  if (target < 4) {
    fail(ErrorCode::InvalidArgument,
         "decimate: a closed mesh keeps at least 4 triangles, asked for " + std::to_string(target));
  }
  if (target >= m.triangles.size()) return m;

  using meshops_detail::TriMesh;
  TriMesh t = meshops_detail::to_trimesh(m, "decimate");
  t.update_face_normals();
  OpenMesh::Decimater::DecimaterT<TriMesh> decimater(t);
  OpenMesh::Decimater::ModQuadricT<TriMesh>::Handle quadric;
  OpenMesh::Decimater::ModNormalFlippingT<TriMesh>::Handle flipping;
  decimater.add(quadric);
  decimater.add(flipping);
  // The quadric's error is a sum of squared distances; it stays the
  // priority (not binary) module, refusing collapses past the bound.
  if (std::isfinite(options.max_error)) {
    decimater.module(quadric).set_max_err(options.max_error * options.max_error, false);
  } else {
    decimater.module(quadric).unset_max_err();
  }
  decimater.module(flipping).set_max_normal_deviation(options.max_normal_deviation);
  if (!decimater.initialize()) fail(ErrorCode::Geometry, "decimate: OpenMesh refused the mesh");
  BudgetObserver observer(budget);
  decimater.set_observer(&observer);
  decimater.decimate_to_faces(0, target);
  decimater.set_observer(nullptr);
  budget.check();
  t.garbage_collection();
  return meshops_detail::from_openmesh(t);
}

}  // namespace versor
