# Runs one libFuzzer target for SECONDS from its seed directories (those that
# exist) and prints its final statistics (executions, corpus size).
#   cmake -DFUZZER=<exe> -DWORK=<dir> -DSECONDS=<n> -DSEEDS=<dir;dir...> -P run_fuzzer.cmake
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}/corpus")
set(dirs "${WORK}/corpus")
foreach(d IN LISTS SEEDS)
  if(IS_DIRECTORY "${d}")
    list(APPEND dirs "${d}")
  endif()
endforeach()
# -timeout: one input slower than 10 s is a finding (a hang); -rss_limit_mb: a memory bomb is one too.
execute_process(COMMAND "${FUZZER}" -max_total_time=${SECONDS} -timeout=10 -rss_limit_mb=2048 -max_len=65536
                        -print_final_stats=1 -artifact_prefix=${WORK}/ ${dirs}
                WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(REGEX MATCH "stat::number_of_executed_units: [0-9]+" runs "${err}")
string(REGEX MATCH "stat::new_units_added: [0-9]+" added "${err}")
message("${FUZZER}: ${runs}, ${added}")
if(NOT rc EQUAL 0)
  string(LENGTH "${err}" n)
  if(n GREATER 20000)
    math(EXPR from "${n} - 20000")
    string(SUBSTRING "${err}" ${from} 20000 err)
  endif()
  message("${err}")
  file(GLOB found "${WORK}/crash-*" "${WORK}/timeout-*" "${WORK}/oom-*" "${WORK}/leak-*")
  message(FATAL_ERROR "fuzzer exited ${rc}; inputs: ${found}")
endif()
