# Runs versor on SCRIPT writing OUT, then admesh on OUT; fails unless admesh
# reports a single part that needed no repair of any kind.
execute_process(COMMAND ${VERSOR} ${SCRIPT} -o ${OUT} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "versor failed (${rc}):\n${out}\n${err}")
endif()
execute_process(COMMAND ${ADMESH} ${OUT} RESULT_VARIABLE rc OUTPUT_VARIABLE report ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "admesh failed (${rc}):\n${report}\n${err}")
endif()
foreach(line
    "Number of parts +: +1"
    "Degenerate facets +: +0"
    "Edges fixed +: +0"
    "Facets removed +: +0"
    "Facets added +: +0"
    "Facets reversed +: +0"
    "Backwards edges +: +0"
    "Normals fixed +: +0"
    "Total disconnected facets +: +0 ")
  if(NOT report MATCHES "${line}")
    message(FATAL_ERROR "admesh does not report '${line}':\n${report}")
  endif()
endforeach()
message(STATUS "admesh accepts ${OUT} with zero repairs")
