# cmake -DGLINT=<glint> -DSOURCE=<glint root> -DWORK=<dir> [-DTIMEOUT=6] -P timeout_determinism.cmake
# Issue 22, finding 15: the same hostile shader (tests/corpus/lambert/hostile/
# endless-loop, which llvmpipe caps, so each case ends after seconds) checked
# three times, the last with a busy loop on every core for its whole run, gets
# the same per-case verdicts every time. With a wall-clock --timeout the loaded
# run finished fewer cases (1/18 against 3/18 in one grade run).
if(NOT DEFINED TIMEOUT)
  set(TIMEOUT 6)
endif()
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(shader "${SOURCE}/tests/corpus/lambert/hostile/endless-loop")
cmake_host_system_information(RESULT cores QUERY NUMBER_OF_LOGICAL_CORES)

function(run_check name)
  string(TIMESTAMP t0 "%s")
  execute_process(COMMAND "${GLINT}" check --task lambert "${shader}/shader.vert" "${shader}/shader.frag"
                          --root "${SOURCE}" --timeout ${TIMEOUT} --json "${WORK}/${name}.json"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(TIMESTAMP t1 "%s")
  math(EXPR wall "${t1} - ${t0}")
  if(NOT rc EQUAL 1)
    message(FATAL_ERROR "${name}: expected exit 1 (a TIMEOUT fails), got ${rc}\n${out}${err}")
  endif()
  file(READ "${WORK}/${name}.json" json)
  string(JSON n LENGTH "${json}" cases)
  math(EXPR last "${n} - 1")
  set(verdicts "")
  foreach(i RANGE ${last})
    string(JSON name_i GET "${json}" cases ${i} name)
    string(JSON verdict_i GET "${json}" cases ${i} verdict)
    string(APPEND verdicts "${name_i}=${verdict_i}\n")
  endforeach()
  message("${name}: ${wall} s wall\n${verdicts}")
  set(verdicts "${verdicts}" PARENT_SCOPE)
endfunction()

run_check(first)
set(first "${verdicts}")
if(NOT first MATCHES "=TIMEOUT")
  message(FATAL_ERROR "the endless loop did not time out under --timeout ${TIMEOUT}:\n${first}")
endif()
run_check(second)
if(NOT verdicts STREQUAL first)
  message(FATAL_ERROR "the second run's verdicts differ from the first's:\n${first}---\n${verdicts}")
endif()

# The load: one busy loop per core, each its own process, ended by its pid.
set(pids "")
foreach(i RANGE 1 ${cores})
  execute_process(COMMAND sh -c "sh -c 'while :; do :; done' >/dev/null 2>&1 </dev/null & echo $!"
                  OUTPUT_VARIABLE pid OUTPUT_STRIP_TRAILING_WHITESPACE)
  list(APPEND pids ${pid})
endforeach()
run_check(loaded)
foreach(pid IN LISTS pids)
  execute_process(COMMAND kill ${pid})
endforeach()
if(NOT verdicts STREQUAL first)
  message(FATAL_ERROR "under load the verdicts differ from the first run's:\n${first}---\n${verdicts}")
endif()
message("the same verdicts in all three runs, the last under ${cores} busy loops")
