# versor_kernel: the C++ modeling kernel. It knows nothing of Lua or of the
# command line. Public headers: include/versor/. CGAL and OpenMesh stay in the
# .cpp files listed under "heavy" so their headers are compiled as few times
# as possible and never reach a user of the kernel; lib3mf and libzip stay in
# io/threemf.cpp, libpng in render/png.cpp. A shared library, so that a program using the installed
# kernel (find_package(versor): versor::kernel) needs none of them to link.
add_library(versor_kernel SHARED
  core/budget.cpp
  core/error.cpp
  core/parallel.cpp
  core/timings.cpp
  math/vec.cpp
  math/quaternion.cpp
  math/matrix.cpp
  math/transform.cpp
  math/affine.cpp
  math/keyframes.cpp
  geometry/mesh.cpp
  geometry/polygon.cpp
  geometry/primitives.cpp
  geometry/extrude.cpp
  geometry/sweep.cpp
  geometry/printable.cpp
  geometry/color.cpp
  model/node.cpp
  model/shape.cpp
  model/eval.cpp
  model/projection.cpp
  csg/plan.cpp
  csg/plane_geom.cpp
  csg/plane_boolean.cpp
  csg/plane_output.cpp
  csg/engine.cpp
  csg/minkowski.cpp
  csg/clip_clipper.cpp
  csg/rings.cpp
  model/export.cpp
  io/atomic_file.cpp
  io/io_util.cpp
  io/paths.cpp
  io/stl.cpp
  io/stl_read.cpp
  io/off.cpp
  io/obj.cpp
  io/read_file.cpp
  io/threemf.cpp
  io/font.cpp
  io/outline.cpp
  io/svg_read.cpp
  io/heightmap.cpp
  meshops/smooth.cpp
  meshops/repair.cpp
  regress/compare.cpp
  render/raster.cpp
  render/png.cpp
  # heavy: CGAL
  geometry/triangulate_cgal.cpp
  geometry/validate_cgal.cpp
  csg/solid_cgal.cpp
  csg/coplanar_cgal.cpp
  csg/hull_cgal.cpp
  regress/distance_cgal.cpp
  # heavy: OpenMesh
  meshops/convert_openmesh.cpp
  meshops/subdivide_openmesh.cpp
  meshops/decimate_openmesh.cpp
)
add_library(versor::kernel ALIAS versor_kernel)
target_include_directories(versor_kernel PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                $<INSTALL_INTERFACE:include>
                                         PRIVATE .)
target_compile_features(versor_kernel PUBLIC cxx_std_20)
target_link_libraries(versor_kernel PRIVATE versor_warnings CGAL::CGAL PkgConfig::POLYCLIPPING
                                            OpenMeshCore OpenMeshTools PkgConfig::LIB3MF
                                            PkgConfig::LIBZIP PkgConfig::FREETYPE
                                            PkgConfig::HARFBUZZ PkgConfig::FONTCONFIG
                                            PkgConfig::TINYXML2 PkgConfig::LIBPNG)
set_target_properties(versor_kernel PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME kernel
                                               VERSION ${PROJECT_VERSION}
                                               SOVERSION ${PROJECT_VERSION_MAJOR})
# Calls inside the library need not go through the PLT: nothing interposes them.
# (-fno-semantic-interposition lets the compiler inline and bind them; the
# linker's -Bsymbolic-functions binds the calls it still makes, to inline
# functions the compiler kept out of line: plane::side() was a PLT call.)
target_compile_options(versor_kernel PRIVATE -fno-semantic-interposition)
target_link_options(versor_kernel PRIVATE -Wl,-Bsymbolic-functions)
