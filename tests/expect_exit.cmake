# Runs a command and checks its exit code (and optionally its output, and what
# glint wrote to a JSON report; see expectations.cmake for every option).
#   cmake -DEXPECT=<code> [-DMATCH=<regex>] [-DJSON=<file> [-DDIAGNOSIS=<mistake>]
#         [-DFAILS=<case>,...] [-DFIT=<param>:<min>:<max>,...] [-DPASSES=<case>]]
#         [-DREMOVE=<file>] -P expect_exit.cmake -- <command> <args>...
# REMOVE is deleted first, so a report the command fails to write is never a stale one.
# ctest's WILL_FAIL accepts any non-zero exit; glint's exit codes mean
# different things (1 fails a case, 2 rejects a shader, 3 bad input), so the
# test pins the exact one.
include("${CMAKE_CURRENT_LIST_DIR}/expectations.cmake")
glint_command_after_dashes(cmd)
if(DEFINED REMOVE)
  file(REMOVE "${REMOVE}")
endif()
execute_process(COMMAND ${cmd} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
glint_check_expectations("${rc}" "${out}${err}")
