# One GoogleTest binary for the kernel and the Lua layer; each TEST becomes a
# CTest test. Script-level checks (admesh on the bundled example) are added
# below as plain CTest tests.
add_executable(versor_tests
  budget_test.cpp
  error_test.cpp
  parallel_test.cpp
  quaternion_test.cpp
  vec_test.cpp
  matrix_test.cpp
  transform_test.cpp
  keyframes_test.cpp
  sweep_test.cpp
  motion_lua_test.cpp
  styles_test.cpp
  mesh_test.cpp
  shapes_test.cpp
  csg_test.cpp
  results_test.cpp
  clip_test.cpp
  io_test.cpp
  export_test.cpp
  regress_test.cpp
  formats_test.cpp
  meshops_test.cpp
  parts_test.cpp
  meshops_lua_test.cpp
  runner_test.cpp
  api_test.cpp
  test_command_test.cpp
  plane_test.cpp
  engine_diff_test.cpp
  render_test.cpp
  watch_test.cpp
  engine_cli_test.cpp
  hostile_test.cpp
  limits_test.cpp
  budget_loops_test.cpp
  outputs_test.cpp
  openscad_test.cpp
  sliver_test.cpp
)
target_link_libraries(versor_tests PRIVATE versor_kernel versor_lua versor_warnings GTest::gtest_main
                                           CGAL::CGAL gmpxx gmp PkgConfig::LIBPNG)
# The Lua layer's private headers, for its tests; the engine's unit tests
# reach its private headers too (kernel/csg/plane_*.h).
target_include_directories(versor_tests PRIVATE ${PROJECT_SOURCE_DIR}/lua ${PROJECT_SOURCE_DIR}/kernel)
target_compile_definitions(versor_tests PRIVATE
  VERSOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  VERSOR_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

include(GoogleTest)
# Sanitizer builds read tests/lsan.supp (a third-party leak in lib3mf's reader).
set(test_env "")
if(VERSOR_SANITIZE)
  set(test_env "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
endif()
if(test_env)
  gtest_discover_tests(versor_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "${test_env}")
else()
  gtest_discover_tests(versor_tests DISCOVERY_TIMEOUT 60)
endif()

# The launcher (lua/launcher.c): started from elsewhere, through a link, and
# without its library.
add_test(NAME launcher.finds_its_library
         COMMAND ${CMAKE_COMMAND} -DVERSOR=$<TARGET_FILE:versor>
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/launcher -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/launcher_check.cmake)

# The same bytes whatever the memory layout (huge pages or not): a minkowski
# sum (CGAL's hull order once followed its handles' addresses) and two
# bench models through the plane engine.
foreach(script ${PROJECT_SOURCE_DIR}/scripts/regression/minkowski_cube_sphere.lua
               ${PROJECT_SOURCE_DIR}/bench/models/plate_holes.lua
               ${PROJECT_SOURCE_DIR}/bench/models/rotated_cubes.lua)
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME determinism.${name}
           COMMAND ${CMAKE_COMMAND} -DVERSOR=$<TARGET_FILE:versor> -DSCRIPT=${script}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/determinism/${name} -P
                   ${CMAKE_CURRENT_SOURCE_DIR}/determinism_check.cmake)
endforeach()

# Every bundled example and every shape script in tests/shapes/ (each asserts
# its own closed-form values) is written by the real executable and read by
# admesh as a slicer would: zero repairs allowed.
find_program(ADMESH admesh)
if(NOT ADMESH)
  message(WARNING "admesh not found: the STL check against a slicer-like reader is skipped")
endif()
file(GLOB shape_scripts CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scripts/examples/*.lua
     ${CMAKE_CURRENT_SOURCE_DIR}/shapes/*.lua)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/shapes)
foreach(script IN LISTS shape_scripts)
  get_filename_component(name ${script} NAME_WE)
  if(ADMESH)
    add_test(NAME admesh.${name}
             COMMAND ${CMAKE_COMMAND} -DVERSOR=$<TARGET_FILE:versor> -DADMESH=${ADMESH}
                     -DSCRIPT=${script} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/shapes/${name}.stl
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/admesh_check.cmake)
  else()
    add_test(NAME script.${name} COMMAND versor ${script})
  endif()
endforeach()

# No sliver is exported (issue 16): admesh makes zero repairs, normals
# included, on the STL of every bench model, of every regression reference
# (models/**/*.off, imported and written as STL) and of the sliver scripts in
# tests/slivers/ (cases that once made admesh fix normals), the last in both
# engines.
if(ADMESH)
  set(admesh_out ${CMAKE_CURRENT_BINARY_DIR}/admesh)
  file(MAKE_DIRECTORY ${admesh_out})
  function(admesh_test name script)
    add_test(NAME admesh.${name}
             COMMAND ${CMAKE_COMMAND} -DVERSOR=$<TARGET_FILE:versor> -DADMESH=${ADMESH}
                     -DSCRIPT=${script} -DOUT=${admesh_out}/${name}.stl ${ARGN}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/admesh_check.cmake)
  endfunction()
  file(GLOB bench_models CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bench/models/*.lua)
  foreach(script IN LISTS bench_models)
    get_filename_component(name ${script} NAME_WE)
    admesh_test(bench.${name} ${script} -DPARTS=ANY)  # rotated_cubes has inner shells
  endforeach()
  file(GLOB sliver_scripts CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/slivers/*.lua)
  foreach(script IN LISTS sliver_scripts)
    get_filename_component(name ${script} NAME_WE)
    admesh_test(sliver.${name} ${script})
    admesh_test(sliver.${name}.cgal ${script} "-DARGS=--engine cgal")
  endforeach()
  file(GLOB_RECURSE references CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/models/*.off)
  # A script returning several shapes that touch has a reference holding
  # them all, which as one mesh is no solid; versor test checks each of its
  # shapes at float precision instead.
  list(FILTER references EXCLUDE REGEX "/models/regression/named_shapes\\.off$")
  foreach(reference IN LISTS references)
    file(RELATIVE_PATH relative ${PROJECT_SOURCE_DIR}/models ${reference})
    string(REGEX REPLACE "\\.off$" "" name ${relative})
    string(REPLACE "/" "." name ${name})
    set(script ${admesh_out}/reference.${name}.lua)
    file(WRITE ${script} "return import(\"${reference}\")\n")
    admesh_test(reference.${name} ${script} -DPARTS=ANY
                "-DARGS=--allow-import '${PROJECT_SOURCE_DIR}/models'")
  endforeach()
endif()

# One script per section of the API (docs/API.md) (tests/api/*.lua): each asserts its own
# results and writes what it returns through the export contract.
set(api_out ${CMAKE_CURRENT_BINARY_DIR}/api)
foreach(section shapes records matrices booleans params)
  file(MAKE_DIRECTORY ${api_out}/${section})  # (-o DIR/ writes into a folder that exists)
endforeach()
foreach(section shapes records matrices booleans)
  add_test(NAME api.${section}
           COMMAND versor ${CMAKE_CURRENT_SOURCE_DIR}/api/${section}.lua -o ${api_out}/${section}/
                   --allow-import ${CMAKE_CURRENT_SOURCE_DIR}/data)
endforeach()
add_test(NAME api.params
         COMMAND versor ${CMAKE_CURRENT_SOURCE_DIR}/api/params.lua -D teeth=40 -D expect_teeth=40
                 -Dhollow=true -o ${api_out}/params/)
add_test(NAME api.params_listed COMMAND versor ${CMAKE_CURRENT_SOURCE_DIR}/api/params.lua --params)
set_tests_properties(api.params_listed PROPERTIES PASS_REGULAR_EXPRESSION
                     "teeth = 20  -- number of teeth\nexpect_teeth = 20")

# Includes point down the layers of kernel/ (math below geometry below csg,
# meshops, io and regress, below model; README "Layout"), public headers
# hold no private or CGAL/OpenMesh header, lua/ uses only public ones.
add_test(NAME layers.includes COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -P
                                      ${CMAKE_CURRENT_SOURCE_DIR}/layers.cmake)

# cmake --install into a temporary prefix, and a program outside the project
# built against it with find_package(versor).
# (A sanitizer build's library needs the consumer built with the same flags.)
set(consumer_flags "")
if(VERSOR_SANITIZE)
  set(consumer_flags "-fsanitize=address,undefined")
endif()
add_test(NAME install.find_package
         COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} "-DFLAGS=${consumer_flags}"
                 -DCONSUMER=${CMAKE_CURRENT_SOURCE_DIR}/install
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/install_check
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_check.cmake)

# The script regression suite, as a user runs it from their project folder:
# every script under scripts/regression/ (the bundled examples included, by
# the link scripts/regression/examples) against its reference in models/.
# Under the sanitizers a script runs some 30 times slower, and the 120 s
# each may take by default is too little for the largest (hinge.lua,
# enclosure.lua) on a busy machine.
set(regression_limits)
if(VERSOR_SANITIZE)
  set(regression_limits --max-seconds 900)
endif()
add_test(NAME regression.suite COMMAND versor test ${regression_limits}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# Every bundled script is within the plane engine's reach: none may need its
# fallback to CGAL (which prints one note and runs at CGAL's speed).
set_tests_properties(regression.suite PROPERTIES FAIL_REGULAR_EXPRESSION
                     "plane engine cannot take")
# The same references hold with the oracle engine (CGAL's corefinement).
add_test(NAME regression.suite_cgal COMMAND versor test --engine cgal ${regression_limits}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# ---- reader fuzz targets --------------------------------------------------------
# One libFuzzer entry point per reader (fuzz/fuzz_*.cpp: stl, off, obj, 3mf,
# 3mf_xml (the model XML, packed before reading), svg, dxf). By default each
# is linked with fuzz/standalone_main.cpp and CTest runs it once over its
# committed corpus, so every build exercises the entry points: a fixed amount
# of work, the same every run. With -DVERSOR_FUZZ=ON and Clang they are real
# libFuzzer binaries instead, built with the kernel compiled again under
# -fsanitize=fuzzer-no-link for coverage; CTest then replays the corpus
# (fuzz.NAME) and makes 2,000 seeded mutations of it (100-200 for 3MF;
# fuzz.NAME.mutations).
# bench/fuzz.sh fuzzes each for a while (see fuzz/standalone_main.cpp).
option(VERSOR_FUZZ "Build the reader fuzz targets with libFuzzer, ASan and UBSan (Clang only)" OFF)
set(VERSOR_LIBFUZZER OFF)
if(VERSOR_FUZZ)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    set(VERSOR_LIBFUZZER ON)
  else()
    message(WARNING "VERSOR_FUZZ needs Clang (CXX=clang++); building the standalone fuzz drivers")
  endif()
endif()

# Each target's corpus: what it reads first, then the other readers' files
# (a reader must refuse them cleanly too), and what fuzzing found
# (fuzz/corpus/NAME: a minimised corpus, crashes once fixed included).
set(data ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus)
set(mesh_data ${data}/good ${data}/broken ${data}/parses_but_open)
set(fuzz_data_stl ${mesh_data} ${corpus}/stl)
set(fuzz_data_off ${mesh_data} ${corpus}/off)
set(fuzz_data_obj ${mesh_data} ${corpus}/obj)
set(fuzz_data_3mf ${data}/3mf ${mesh_data} ${corpus}/3mf)
set(fuzz_data_3mf_xml ${corpus}/3mf_xml)
set(fuzz_data_svg ${data}/outline ${mesh_data} ${corpus}/svg)
set(fuzz_data_dxf ${data}/outline ${mesh_data} ${corpus}/dxf)
set(VERSOR_FUZZ_TARGETS stl off obj 3mf 3mf_xml svg dxf)

if(VERSOR_LIBFUZZER)
  set(VERSOR_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
                        -fno-omit-frame-pointer)
  # The kernel's own sources, instrumented for coverage.
  get_target_property(kernel_sources versor_kernel SOURCES)
  get_target_property(kernel_dir versor_kernel SOURCE_DIR)
  list(TRANSFORM kernel_sources PREPEND "${kernel_dir}/")
  add_library(versor_kernel_fuzz STATIC ${kernel_sources})
  target_include_directories(versor_kernel_fuzz PUBLIC ${kernel_dir}/include PRIVATE ${kernel_dir})
  target_compile_features(versor_kernel_fuzz PUBLIC cxx_std_20)
  target_compile_options(versor_kernel_fuzz PRIVATE -fsanitize=fuzzer-no-link,address,undefined
                                                    -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_libraries(versor_kernel_fuzz PRIVATE CGAL::CGAL PkgConfig::POLYCLIPPING OpenMeshCore
                                                   OpenMeshTools PkgConfig::LIB3MF PkgConfig::LIBZIP
                                                   PkgConfig::FREETYPE PkgConfig::HARFBUZZ
                                                   PkgConfig::FONTCONFIG PkgConfig::TINYXML2
                                                   PkgConfig::LIBPNG)
endif()

foreach(reader IN LISTS VERSOR_FUZZ_TARGETS)
  set(target fuzz_${reader})
  set(dirs)
  foreach(dir IN LISTS fuzz_data_${reader})
    if(IS_DIRECTORY ${dir})
      list(APPEND dirs ${dir})
    endif()
  endforeach()
  if(VERSOR_LIBFUZZER)
    add_executable(${target} fuzz/${target}.cpp)
    target_compile_options(${target} PRIVATE ${VERSOR_FUZZ_FLAGS})
    target_link_options(${target} PRIVATE ${VERSOR_FUZZ_FLAGS})
    target_link_libraries(${target} PRIVATE versor_kernel_fuzz versor_warnings)
    # libFuzzer runs the files it is given once (a folder would start fuzzing).
    set(files)
    foreach(dir IN LISTS dirs)
      file(GLOB dir_files CONFIGURE_DEPENDS ${dir}/*)
      list(APPEND files ${dir_files})
    endforeach()
    add_test(NAME fuzz.${reader} COMMAND ${target} ${files})
    # A fixed number of seeded mutations (fewer through lib3mf, ~40 ms each
    # under the sanitizers, and no leak check: lib3mf's known leak would have
    # it run after every input); new inputs go to a scratch folder.
    set(runs 2000)
    set(leaks 1)
    if(reader STREQUAL "3mf")
      set(runs 200)
      set(leaks 0)
    elseif(reader STREQUAL "3mf_xml")
      set(runs 100)
      set(leaks 0)
    endif()
    set(scratch ${CMAKE_CURRENT_BINARY_DIR}/fuzz_scratch/${reader})
    file(MAKE_DIRECTORY ${scratch})
    add_test(NAME fuzz.${reader}.mutations
             COMMAND ${target} -seed=1 -runs=${runs} -detect_leaks=${leaks} -max_len=4096 -timeout=20
                     ${scratch} ${dirs})
    # (lib3mf's known leak of libzip memory: tests/lsan.supp)
    set_tests_properties(fuzz.${reader} fuzz.${reader}.mutations PROPERTIES ENVIRONMENT
                         "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
  else()
    add_executable(${target} fuzz/${target}.cpp fuzz/standalone_main.cpp)
    target_link_libraries(${target} PRIVATE versor_kernel versor_warnings)
    add_test(NAME fuzz.${reader} COMMAND ${target} ${dirs})
  endif()
  # (the XML target packs its input with a private helper, io/io_util.h)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/kernel)
endforeach()

if(test_env)
  get_property(script_tests DIRECTORY PROPERTY TESTS)
  set_tests_properties(${script_tests} PROPERTIES ENVIRONMENT "${test_env}")
endif()
