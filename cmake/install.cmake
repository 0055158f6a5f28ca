# What `cmake --install BUILD [--prefix DIR]` puts where:
#   lib/libversor_kernel.so*            the kernel (shared; its CGAL, OpenMesh,
#                                       Clipper, lib3mf and libzip are its own)
#   include/versor/*.h                  the kernel's public headers
#   lib/cmake/versor/versorConfig.cmake find_package(versor) -> versor::kernel
#   bin/versor                          the command's launcher (lua/launcher.c)
#   lib/libversor_cli.so*               the command, which the launcher loads
#   share/versor/versor.d.lua           type definitions for editors (LuaLS)
# (Run paths: CMAKE_INSTALL_RPATH, in the top CMakeLists.txt.)
include(CMakePackageConfigHelpers)

set(versor_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/versor)
install(TARGETS versor_kernel EXPORT versorTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/kernel/include/versor
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS versor RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS versor_cli LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} NAMELINK_SKIP)
install(FILES ${PROJECT_SOURCE_DIR}/lua/versor.d.lua DESTINATION ${CMAKE_INSTALL_DATADIR}/versor)

install(EXPORT versorTargets NAMESPACE versor:: DESTINATION ${versor_cmake_dir})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/versorConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/versorConfig.cmake
                              INSTALL_DESTINATION ${versor_cmake_dir})
# Before 1.0 a minor release may change the API.
write_basic_package_version_file(${CMAKE_BINARY_DIR}/versorConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/versorConfig.cmake ${CMAKE_BINARY_DIR}/versorConfigVersion.cmake
        DESTINATION ${versor_cmake_dir})
