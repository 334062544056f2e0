# A batch fixture: runs one glint process for many tests (`glint batch` of a
# task's corpus, `glint run` of a task's cases), then judges every entry's
# expectations in this same process and writes each entry's verdict file:
# `ok`, or what failed. Each entry's own ctest test (entry_verdict.sh) only
# reads its file, so a failure is still reported under the entry's name, but
# the suite starts no CMake per entry (about 70 ms of CPU each, for ~650
# entries).
#   cmake -DENTRIES=<entries.cmake> -DEXPECT_RUN=<regex over exit codes>
#         [-DREMOVE=<file>] -P batch_fixture.cmake -- <command> <args>...
# ENTRIES (written by tests/cases.cmake) calls, once per entry,
#   glint_entry(<verdict file> [RESULT <DIR/NAME>] [JSON <report>] [KEY VALUE]...)
# with the keys of expectations.cmake (EXPECT, MATCH, DIAGNOSIS, FAILS, FIT,
# FIX_FILE, WARNS, WARNS_GIVEN, WORDS_FILE, NO_DIAGNOSIS, NO_FIX, PASSES). RESULT: a `glint batch` entry's
# DIR/NAME.{exit,out,json}; without it, JSON is a report whose exit code is
# the fixture's (PASSES).
# The fixture fails only when the command's exit code is not EXPECT_RUN, or an
# entry cannot be judged at all (an error of this script): an entry that
# fails its expectations fails its own test, not the fixture.
include("${CMAKE_CURRENT_LIST_DIR}/expectations.cmake")
glint_command_after_dashes(cmd)

# First every verdict of an earlier run goes, so none can outlive a run that fails.
function(glint_entry verdict)
  file(REMOVE "${verdict}")
endfunction()
include("${ENTRIES}")
if(DEFINED REMOVE)
  file(REMOVE "${REMOVE}")
endif()

execute_process(COMMAND ${cmd} RESULT_VARIABLE run_rc OUTPUT_VARIABLE run_out ERROR_VARIABLE run_err)
message("${run_out}${run_err}")
if(NOT "${run_rc}" MATCHES "^(${EXPECT_RUN})$")
  message(FATAL_ERROR "expected exit code ${EXPECT_RUN}, got ${run_rc}")
endif()

set(GLINT_COLLECT_FAILURE TRUE)
set(entries_failed 0)
function(glint_entry verdict)
  set(keys RESULT JSON EXPECT MATCH DIAGNOSIS FAILS FIT FIX_FILE WARNS WARNS_GIVEN WORDS_FILE NO_DIAGNOSIS NO_FIX PASSES)
  # PARSE_ARGV keeps each value whole (a regex, a path), empty ones included.
  cmake_parse_arguments(PARSE_ARGV 1 E "" "${keys}" "")
  foreach(key IN LISTS keys)
    if(DEFINED E_${key})
      set(${key} "${E_${key}}")
    endif()
  endforeach()
  unset(GLINT_FAILURE)
  if(DEFINED RESULT)
    if(NOT EXISTS "${RESULT}.exit")
      set(GLINT_FAILURE "the batch left no result for this entry (${RESULT}.exit)")
    else()
      file(STRINGS "${RESULT}.exit" rc LIMIT_COUNT 1)
      file(READ "${RESULT}.out" out)
      set(JSON "${RESULT}.json")
      glint_check_expectations("${rc}" "${out}")
    endif()
  else()
    glint_check_expectations("" "")
  endif()
  if(DEFINED GLINT_FAILURE)
    file(WRITE "${verdict}" "${GLINT_FAILURE}\n")
    math(EXPR n "${entries_failed} + 1")
    set(entries_failed ${n} PARENT_SCOPE)
  else()
    file(WRITE "${verdict}" "ok\n")
  endif()
endfunction()
include("${ENTRIES}")
message("batch_fixture: ${entries_failed} entries fail their expectations (their own tests say which and why)")
