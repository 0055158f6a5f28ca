# The `versor` launcher (lua/launcher.c) finds and runs the command's library
# from wherever it is started, and says so plainly when the library is not
# where it should be:
#   cmake -DVERSOR=<build>/bin/versor -DWORK=<scratch dir> -P launcher_check.cmake
cmake_minimum_required(VERSION 3.20)

file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/alone)
file(WRITE ${WORK}/cube.lua "return cube(2)\n")
function(run expect_status expect_err)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err
                  WORKING_DIRECTORY ${WORK})
  if(NOT status EQUAL expect_status)
    message(FATAL_ERROR "exit ${status}, not ${expect_status}: ${ARGN}\n${out}\n${err}")
  endif()
  if(NOT err MATCHES "${expect_err}")
    message(FATAL_ERROR "stderr does not match '${expect_err}': ${ARGN}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

# From another folder, with huge pages and without, and through a symbolic link.
run(0 "" ${VERSOR} ${WORK}/cube.lua -o ${WORK}/a.stl)
if(NOT out MATCHES "wrote .*a.stl: 12 triangles, volume 8")
  message(FATAL_ERROR "versor printed: ${out}")
endif()
run(0 "" ${CMAKE_COMMAND} -E env VERSOR_SMALL_PAGES=1 ${VERSOR} ${WORK}/cube.lua -o ${WORK}/b.stl)
file(CREATE_LINK ${VERSOR} ${WORK}/linked-versor SYMBOLIC)
run(0 "" ${WORK}/linked-versor --version)
# The launcher copied without its library: one line, status 1, no crash.
file(COPY ${VERSOR} DESTINATION ${WORK}/alone)
run(1 "^versor: cannot load the command's library: .*libversor_cli" ${WORK}/alone/versor --version)
message(STATUS "the launcher ran from ${WORK} and refused to run without its library")
