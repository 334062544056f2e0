# One entry of a `glint batch` fixture: reads RESULT.exit, RESULT.out and
# RESULT.json (written by `glint batch ... --out DIR` for entry NAME, RESULT =
# DIR/NAME) and asserts what expect_exit.cmake asserts of a glint process.
#   cmake -DRESULT=<DIR/NAME> -DEXPECT=<code> [-DMATCH=...] [-DDIAGNOSIS=...]
#         [-DFAILS=...] [-DFIT=...] -P batch_entry.cmake
#   cmake -DJSON=<report> -DPASSES=<case> -P batch_entry.cmake: one case of a
#         fixture's `glint run` report (its exit code is the fixture's).
include("${CMAKE_CURRENT_LIST_DIR}/expectations.cmake")
if(NOT DEFINED RESULT)
  glint_check_expectations("" "")
  return()
endif()
if(NOT EXISTS "${RESULT}.exit")
  message(FATAL_ERROR "the batch left no result for this entry (${RESULT}.exit)")
endif()
file(STRINGS "${RESULT}.exit" rc LIMIT_COUNT 1)
file(READ "${RESULT}.out" out)
message("${out}")
set(JSON "${RESULT}.json")
glint_check_expectations("${rc}" "${out}")
