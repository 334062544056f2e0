# Runs a command and checks its exit code (and optionally its output, and the
# diagnosis glint wrote to a JSON report).
#   cmake -DEXPECT=<code> [-DMATCH=<regex>] [-DJSON=<file> -DDIAGNOSIS=<mistake>]
#         -P expect_exit.cmake -- <command> <args>...
# ctest's WILL_FAIL accepts any non-zero exit; glint's exit codes mean
# different things (1 fails a case, 2 rejects a shader, 3 bad input), so the
# test pins the exact one.
set(cmd)
set(after_dashes FALSE)
foreach(i RANGE 1 ${CMAKE_ARGC})
  if(i EQUAL CMAKE_ARGC)
    break()
  endif()
  if(after_dashes)
    list(APPEND cmd "${CMAKE_ARGV${i}}")
  elseif("${CMAKE_ARGV${i}}" STREQUAL "--")
    set(after_dashes TRUE)
  endif()
endforeach()
execute_process(COMMAND ${cmd} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT "${rc}" STREQUAL "${EXPECT}")
  message(FATAL_ERROR "expected exit code ${EXPECT}, got ${rc}")
endif()
if(DEFINED MATCH AND NOT "${out}${err}" MATCHES "${MATCH}")
  message(FATAL_ERROR "output does not match: ${MATCH}")
endif()
if(DEFINED DIAGNOSIS)
  file(READ "${JSON}" report)
  string(JSON got ERROR_VARIABLE json_error GET "${report}" diagnosis mistake)
  if(json_error OR NOT "${got}" STREQUAL "${DIAGNOSIS}")
    message(FATAL_ERROR "expected the diagnosis ${DIAGNOSIS}, got '${got}' ${json_error}")
  endif()
endif()
