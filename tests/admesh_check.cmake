# Runs versor on SCRIPT (with ARGS, a command line's words) writing OUT, then admesh
# on OUT; fails unless admesh reports that the file needed no repair of any
# kind, and PARTS parts (default 1; ANY: any number).
if(NOT DEFINED PARTS)
  set(PARTS 1)
endif()
separate_arguments(ARGS UNIX_COMMAND "${ARGS}")
execute_process(COMMAND ${VERSOR} ${SCRIPT} -o ${OUT} ${ARGS} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "versor failed (${rc}):\n${out}\n${err}")
endif()
execute_process(COMMAND ${ADMESH} ${OUT} RESULT_VARIABLE rc OUTPUT_VARIABLE report ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "admesh failed (${rc}):\n${report}\n${err}")
endif()
set(lines
    "Degenerate facets +: +0"
    "Edges fixed +: +0"
    "Facets removed +: +0"
    "Facets added +: +0"
    "Facets reversed +: +0"
    "Backwards edges +: +0"
    "Normals fixed +: +0"
    "Total disconnected facets +: +0 ")
if(NOT PARTS STREQUAL "ANY")
  list(APPEND lines "Number of parts +: +${PARTS} ")
endif()
foreach(line IN LISTS lines)
  if(NOT report MATCHES "${line}")
    message(FATAL_ERROR "admesh does not report '${line}':\n${report}")
  endif()
endforeach()
message(STATUS "admesh accepts ${OUT} with zero repairs")
