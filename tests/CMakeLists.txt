# One GoogleTest binary for the kernel and the Lua layer; each TEST becomes a
# CTest test. Script-level checks (admesh on the bundled example) are added
# below as plain CTest tests.
add_executable(versor_tests
  quaternion_test.cpp
  matrix_test.cpp
  transform_test.cpp
  styles_test.cpp
  mesh_test.cpp
  io_test.cpp
  lua_test.cpp
)
target_link_libraries(versor_tests PRIVATE versor_kernel versor_lua versor_warnings GTest::gtest_main)
target_compile_definitions(versor_tests PRIVATE
  VERSOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  VERSOR_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

include(GoogleTest)
gtest_discover_tests(versor_tests DISCOVERY_TIMEOUT 60)

# The bundled example, written by the real executable and read by admesh as a
# slicer would: zero repairs allowed.
find_program(ADMESH admesh)
if(ADMESH)
  add_test(NAME admesh.origin_circle
           COMMAND ${CMAKE_COMMAND} -DVERSOR=$<TARGET_FILE:versor> -DADMESH=${ADMESH}
                   -DSCRIPT=${PROJECT_SOURCE_DIR}/scripts/examples/origin_circle.lua
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/origin_circle.stl
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/admesh_check.cmake)
else()
  message(WARNING "admesh not found: the STL check against a slicer-like reader is skipped")
endif()
