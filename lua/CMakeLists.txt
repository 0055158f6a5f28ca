# versor_lua: bindings (type conversion only) and the runner; versor: main().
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

add_executable(versor main.cpp)
target_link_libraries(versor PRIVATE versor_lua versor_warnings)
