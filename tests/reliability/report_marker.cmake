# A report directory is whole or marked INCOMPLETE: a finished run leaves
# neither the marker nor *.tmp files; a run killed with SIGKILL mid-way
# leaves the marker (and no orphaned child still writing into it).
#   cmake -DGLINT=<glint> -DOUT=<dir> -DROOT=<source tree> -P report_marker.cmake
file(REMOVE_RECURSE "${OUT}")
set(pair "${ROOT}/shaders/lambert.vert" "${ROOT}/shaders/lambert.frag")
execute_process(COMMAND "${GLINT}" check --task lambert ${pair} --report "${OUT}/whole" --root "${ROOT}"
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the reference shader's check exited ${rc}")
endif()
file(GLOB_RECURSE leftovers "${OUT}/whole/*.tmp*" "${OUT}/whole/INCOMPLETE")
if(leftovers OR NOT EXISTS "${OUT}/whole/report.json")
  message(FATAL_ERROR "a finished report holds ${leftovers} (report.json there: ${OUT}/whole/report.json)")
endif()
# The endless-loop shader keeps its child busy until the timeout; kill glint under it.
set(loop "${ROOT}/tests/corpus/lambert/hostile/endless-loop")
execute_process(COMMAND sh -c "\"$0\" check --task lambert \"$1\" \"$2\" --report \"$3\" --timeout 30 --root \"$4\" >/dev/null 2>&1 & p=$!; sleep 3; kill -9 $p; wait $p; sleep 1; pgrep -f -- \"--report $3\" >/dev/null && echo ORPHAN; true"
                        "${GLINT}" "${loop}/shader.vert" "${loop}/shader.frag" "${OUT}/killed" "${ROOT}"
                OUTPUT_VARIABLE orphan)
if(NOT EXISTS "${OUT}/killed/INCOMPLETE")
  message(FATAL_ERROR "a report directory whose glint was killed is not marked INCOMPLETE")
endif()
if(orphan MATCHES "ORPHAN")
  message(FATAL_ERROR "the GL child outlived its killed parent")
endif()
