# versor_lua: bindings (type conversion only) and the runner; versor_cli: the
# command proper, a shared library; versor: the program that loads it
# (launcher.c says why: the process starts with huge pages at a millisecond's
# cost instead of twelve).
add_library(versor_lua
  convert.cpp
  bind_math.cpp
  bind_shape.cpp
  bind_meshops.cpp
  bind_script.cpp
  bind_testing.cpp
  bind_require.cpp
  bind_text.cpp
  script.cpp
  runner.cpp
  test_command.cpp
  limit_options.cpp
  watch.cpp
  watchdog.cpp
  patterns.cpp
)
# Private headers (bindings.h, script.h, ...): not on any user's include path.
target_include_directories(versor_lua PRIVATE .)
target_compile_features(versor_lua PUBLIC cxx_std_20)
target_link_libraries(versor_lua PUBLIC versor_kernel PkgConfig::LUA PRIVATE versor_warnings CLI11::CLI11)
target_compile_definitions(versor_lua PRIVATE VERSOR_VERSION="${PROJECT_VERSION}")

# (Position independent: it is linked into versor_cli.)
set_target_properties(versor_lua PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(versor_cli SHARED cli.cpp)
target_link_libraries(versor_cli PRIVATE versor_lua versor_warnings)
# Only its entry point is seen from outside.
set_target_properties(versor_cli PROPERTIES CXX_VISIBILITY_PRESET hidden
                                            VISIBILITY_INLINES_HIDDEN ON
                                            VERSION ${PROJECT_VERSION}
                                            SOVERSION ${PROJECT_VERSION_MAJOR})

add_executable(versor launcher.c)
target_link_libraries(versor PRIVATE versor_warnings ${CMAKE_DL_LIBS})
set(versor_cli_file "libversor_cli.so.${PROJECT_VERSION_MAJOR}")
target_compile_definitions(versor PRIVATE VERSOR_CLI_LIBRARY="${versor_cli_file}"
                                          VERSOR_CLI_FROM_BIN="${versor_bin_to_lib}/${versor_cli_file}")
# versor loads versor_cli from lib/ beside bin/ (built and installed alike);
# built with it.
add_dependencies(versor versor_cli)
set_target_properties(versor PROPERTIES C_STANDARD 11)
