# cmake -DWORK=<install/deb's dir> -P completion.cmake
# The packaged bash completion, sourced in a bash with nothing else loaded,
# completes "glint <TAB>" to every verb that the packaged glint --help lists,
# "glint <verb> --<TAB>" to every option of that verb's --help, "glint ch<TAB>"
# to check alone, "glint check --task <TAB>" to the five tasks and
# "glint check --images <TAB>" to the two choices.
cmake_policy(SET CMP0057 NEW)  # IN_LIST
set(root "${WORK}/root")
set(script "${root}/usr/share/bash-completion/completions/glint")
set(glint "${root}/usr/bin/glint")
find_program(BASH bash)
if(NOT BASH)
  message("GLINT_SKIP: no bash")
  return()
endif()
if(NOT EXISTS "${script}")
  message(FATAL_ERROR "the package has no usr/share/bash-completion/completions/glint")
endif()

# complete(<out> word...): COMPREPLY for the command line "word... <cursor>".
function(complete out_var)
  set(words "")
  foreach(w IN LISTS ARGN)  # IN LISTS keeps the empty word the cursor is on
    string(APPEND words " '${w}'")
  endforeach()
  execute_process(COMMAND ${BASH} --norc --noprofile -c
                          "source '${script}' || exit 9; COMP_WORDS=(${words}); COMP_CWORD=$((\${#COMP_WORDS[@]} - 1)); _glint; printf '%s\\n' \"\${COMPREPLY[@]}\""
                  RESULT_VARIABLE rc OUTPUT_VARIABLE reply ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT err STREQUAL "")
    message(FATAL_ERROR "completing '${ARGN}' exited ${rc}:\n${err}")
  endif()
  string(REGEX REPLACE "\n$" "" reply "${reply}")
  string(REPLACE "\n" ";" reply "${reply}")
  set(${out_var} "${reply}" PARENT_SCOPE)
endfunction()

function(expect_all got wanted what)
  foreach(w IN LISTS wanted)
    if(NOT w IN_LIST got)
      message(FATAL_ERROR "${what}: '${w}' is not offered; offered: ${got}")
    endif()
  endforeach()
endfunction()

execute_process(COMMAND "${glint}" --help OUTPUT_VARIABLE help RESULT_VARIABLE rc)
string(REGEX MATCH "\nSubcommands:\n[^\n]*(\n  [^\n]*)*" verbs_part "${help}")
string(REGEX MATCHALL "\n  [a-z][a-z-]*" verbs "${verbs_part}")
string(REPLACE "\n  " "" verbs "${verbs}")
list(LENGTH verbs n)
if(NOT rc EQUAL 0 OR n LESS 2 OR NOT "check" IN_LIST verbs)
  message(FATAL_ERROR "could not read the verbs from glint --help (exit ${rc}):\n${help}")
endif()

complete(got glint "")
expect_all("${got}" "${verbs}" "glint <TAB>")
complete(got glint ch)
if(NOT got STREQUAL "check")
  message(FATAL_ERROR "glint ch<TAB> offers '${got}', expected check alone")
endif()
foreach(verb IN LISTS verbs)
  execute_process(COMMAND "${glint}" ${verb} --help OUTPUT_VARIABLE verb_help)
  string(REGEX MATCHALL "\n  -[^ \n]+" options "${verb_help}")
  string(REPLACE "\n  " "" options "${options}")
  string(REPLACE "," ";" options "${options}")
  complete(got glint ${verb} -)
  expect_all("${got}" "${options}" "glint ${verb} -<TAB>")
  list(LENGTH options count)
  message("glint ${verb} -<TAB>: ${count} options offered")
endforeach()
complete(got glint check --task "")
expect_all("${got}" "lambert;gouraud;phong;blinn-phong;flat" "glint check --task <TAB>")
complete(got glint check --images "")
expect_all("${got}" "all;failing" "glint check --images <TAB>")
complete(got glint grade --jobs 2 --task p)
if(NOT got STREQUAL "phong")
  message(FATAL_ERROR "glint grade --jobs 2 --task p<TAB> offers '${got}', expected phong")
endif()
message("the completion offers all ${n} verbs: ${verbs}")
