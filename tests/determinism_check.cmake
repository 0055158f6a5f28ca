# The same script writes the same bytes whatever the memory layout: run
# with glibc's huge pages and with normal pages (VERSOR_SMALL_PAGES=1, which
# moves every allocation), the files must be identical.
#   cmake -DVERSOR=<versor> -DSCRIPT=<script.lua> -DWORK=<scratch dir> -P determinism_check.cmake
cmake_minimum_required(VERSION 3.20)

file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
foreach(mode huge small)
  set(env "")
  if(mode STREQUAL "small")
    set(env VERSOR_SMALL_PAGES=1)
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} -E env ${env} ${VERSOR} ${SCRIPT} -o ${WORK}/${mode}.stl
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "versor failed (${status}) with ${mode} pages:\n${out}\n${err}")
  endif()
endforeach()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/huge.stl ${WORK}/small.stl
                RESULT_VARIABLE differ)
if(differ)
  message(FATAL_ERROR "${SCRIPT}: the STL files differ between huge and normal pages")
endif()
message(STATUS "${SCRIPT}: the same bytes with huge and normal pages")
