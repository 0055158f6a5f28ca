# Installs the build into a fresh prefix and builds a program outside the
# project against it (tests/install/), the way a library user would:
#   cmake -DBUILD=<build dir> -DCONSUMER=<tests/install> -DWORK=<scratch dir>
#         [-DFLAGS=<compiler and linker flags>] -P install_check.cmake
cmake_minimum_required(VERSION 3.20)

file(REMOVE_RECURSE ${WORK})
set(prefix ${WORK}/prefix)
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "failed (${status}): ${ARGN}\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

run(${CMAKE_COMMAND} --install ${BUILD} --prefix ${prefix})
foreach(installed bin/versor include/versor/shape.h include/versor/budget.h
                  share/versor/versor.d.lua)
  if(NOT EXISTS ${prefix}/${installed})
    message(FATAL_ERROR "cmake --install did not install ${installed}")
  endif()
endforeach()
file(GLOB_RECURSE config ${prefix}/*/versorConfig.cmake)
if(NOT config)
  message(FATAL_ERROR "cmake --install did not install versorConfig.cmake")
endif()
file(GLOB_RECURSE private ${prefix}/include/*bindings.h ${prefix}/include/*node.h)
if(private)
  message(FATAL_ERROR "private headers were installed: ${private}")
endif()

run(${CMAKE_COMMAND} -S ${CONSUMER} -B ${WORK}/consumer -DCMAKE_PREFIX_PATH=${prefix}
    -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS=${FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${FLAGS}")
run(${CMAKE_COMMAND} --build ${WORK}/consumer)
run(${WORK}/consumer/consumer ${WORK}/cut.stl)
if(NOT out MATCHES "^volume 7, closed\n[0-9]+ triangles, volume 7, bounds \\(0, 0, 0\\) to \\(2, 2, 2\\)")
  message(FATAL_ERROR "the consumer printed: ${out}")
endif()
# The installed command runs from its prefix (it finds the library beside it).
run(${prefix}/bin/versor --version)
if(NOT out MATCHES "^versor ")
  message(FATAL_ERROR "the installed versor printed: ${out}")
endif()
message(STATUS "installed into ${prefix}; a program built against it ran")
