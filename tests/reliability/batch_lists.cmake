# glint batch with hostile lists (issue 22, findings 9 and 10): every one a
# clear input error (exit 3) before anything runs, or a result per entry.
#   cmake -DGLINT=<glint> -DSOURCE=<glint root> -DWORK=<dir> -P batch_lists.cmake
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(broken "${SOURCE}/tests/corpus/lambert/broken/syntax-error")
set(pair "\"${broken}/shader.vert\", \"${broken}/shader.frag\", \"--root\", \"${SOURCE}\"")

# refused(NAME CODE MATCH LIST-TEXT): glint batch on that list exits CODE saying MATCH.
function(refused name code match text)
  file(WRITE "${WORK}/${name}.json" "${text}")
  execute_process(COMMAND "${GLINT}" batch "${WORK}/${name}.json" --out "${WORK}/${name}-out"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL code OR NOT "${out}${err}" MATCHES "${match}")
    message(FATAL_ERROR "${name}: expected exit ${code} matching '${match}', got ${rc}:\n${out}${err}")
  endif()
  message("${name}: exit ${rc}: ${out}${err}")
endfunction()

string(REPEAT "a" 251 long)
string(REPEAT "d/" 40 deep)
refused(nul-name 3 "entry 0 name 'a\\\\x00b': holds a NUL or control byte"
        "[{\"name\": \"a\\u0000b\", \"args\": [\"--task\", \"lambert\", ${pair}]}]")
refused(duplicate-name 3 "entry 1 name './x': the same as entry 0's \\('x'\\)"
        "[{\"name\": \"x\", \"args\": [${pair}]}, {\"name\": \"./x\", \"args\": [${pair}]}]")
refused(long-name 3 "a part of it is 251 bytes"
        "[{\"name\": \"${long}\", \"args\": [${pair}]}]")
refused(deep-name 3 "41 folders deep"
        "[{\"name\": \"${deep}x\", \"args\": [${pair}]}]")
refused(slash-name 3 "must end in a file name"
        "[{\"name\": \"x/\", \"args\": [${pair}]}]")

# Entries that run: --json=FILE is check's --json; --help and an unknown option are that entry's usage error.
file(WRITE "${WORK}/mixed.json" "[
  {\"name\": \"own-json\", \"args\": [\"--task\", \"lambert\", \"--json=${WORK}/custom.json\", ${pair}]},
  {\"name\": \"help\", \"args\": [\"--help\"]},
  {\"name\": \"unknown\", \"args\": [\"--tsk\", \"lambert\", ${pair}]}
]")
execute_process(COMMAND "${GLINT}" batch "${WORK}/mixed.json" --out "${WORK}/mixed-out"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "mixed: glint batch exited ${rc}")
endif()
if(NOT EXISTS "${WORK}/custom.json" OR EXISTS "${WORK}/mixed-out/own-json.json")
  message(FATAL_ERROR "own-json: --json=FILE was not taken as the entry's report")
endif()
file(READ "${WORK}/mixed-out/own-json.exit" code)
if(NOT code MATCHES "^2")
  message(FATAL_ERROR "own-json: expected the broken pair's exit 2, got ${code}")
endif()
foreach(entry_match "help:3:--help: a batch entry is a check to run, and has no help to show"
                    "unknown:3:--tsk: check has no such option")
  string(REPLACE ":" ";" parts "${entry_match}")
  list(GET parts 0 entry)
  list(GET parts 1 want)
  list(GET parts 2 match)
  file(READ "${WORK}/mixed-out/${entry}.exit" code)
  file(READ "${WORK}/mixed-out/${entry}.out" text)
  if(NOT code MATCHES "^${want}" OR NOT text MATCHES "${match}" OR text MATCHES "caught in your main")
    message(FATAL_ERROR "${entry}: expected exit ${want} saying '${match}', got ${code}: ${text}")
  endif()
endforeach()
