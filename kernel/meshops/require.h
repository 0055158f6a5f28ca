// Private to meshops/: the precondition every smoothing operation shares.
#pragma once

#include <string>

#include <versor/mesh.h>

namespace versor::meshops_detail {

// Throws Error(Geometry) "<what> needs a closed 2-manifold (repair() may
// help): ..." unless check_manifold(m).ok(); an empty mesh is refused too.
void require_closed_manifold(const Mesh& m, const std::string& what);

}  // namespace versor::meshops_detail
