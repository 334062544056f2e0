# cmake -DGLINT=<glint> -DOUT=<dir> -DVERSION=<x.y.z> [-DHELP2MAN=<help2man>] -P cli_docs.cmake
#
# The man page and the bash completion, both read from the built binary's own
# --help and each verb's --help, so neither can list a verb or an option the
# binary does not take (nor miss one it does):
#   OUT/glint.bash-completion   completes the verbs, each verb's options, and
#                               the values of options whose help lists them as
#                               "a | b | c" (--task) or CLI11 checks them
#                               against a set (--images TEXT:{all,failing})
#   OUT/glint.h2m               help2man's include: each verb's --help as a
#                               COMMANDS section, and SEE ALSO
#   OUT/glint.1, OUT/glint.1.gz help2man's page (only with HELP2MAN)
cmake_policy(SET CMP0057 NEW)  # IN_LIST
foreach(v GLINT OUT VERSION)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "cli_docs.cmake needs -D${v}=")
  endif()
endforeach()

function(run_help out_var)
  execute_process(COMMAND "${GLINT}" ${ARGN} --help RESULT_VARIABLE rc OUTPUT_VARIABLE text ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "glint ${ARGN} --help exited ${rc}:\n${text}${err}")
  endif()
  # CLI11 names the program as it was run: the build tree's path here.
  string(REPLACE "${GLINT}" "glint" text "${text}")
  set(${out_var} "${text}" PARENT_SCOPE)
endfunction()

# The lines of one "Heading:" section of CLI11's help, up to the next blank line.
function(help_section text heading out_var)
  string(FIND "${text}" "\n${heading}:\n" at)
  if(at EQUAL -1)
    set(${out_var} "" PARENT_SCOPE)
    return()
  endif()
  string(LENGTH "\n${heading}:\n" skip)
  math(EXPR at "${at} + ${skip}")
  string(SUBSTRING "${text}" ${at} -1 rest)
  string(FIND "${rest}" "\n\n" end)
  if(NOT end EQUAL -1)
    string(SUBSTRING "${rest}" 0 ${end} rest)
  endif()
  string(REPLACE ";" "\\;" rest "${rest}")
  string(REPLACE "\n" ";" lines "${rest}")
  set(${out_var} "${lines}" PARENT_SCOPE)
endfunction()

run_help(top)
help_section("${top}" "Subcommands" verb_lines)
set(verbs)
foreach(line IN LISTS verb_lines)
  if(line MATCHES "^  ([a-z][a-z0-9-]*)( |$)")
    list(APPEND verbs "${CMAKE_MATCH_1}")
  endif()
endforeach()
list(LENGTH verbs verb_count)
if(verb_count LESS 2)
  message(FATAL_ERROR "found ${verb_count} verbs in glint --help; has CLI11's help format changed?\n${top}")
endif()
set(top_options)
help_section("${top}" "Options" top_option_lines)
foreach(line IN LISTS top_option_lines)
  if(line MATCHES "^  (-[^ ]+)")
    string(REPLACE "," ";" names "${CMAKE_MATCH_1}")
    list(APPEND top_options ${names})
  endif()
endforeach()

# Per verb: its options, and "option=values" for those whose help is a list of
# alternatives ("lambert | gouraud | phong | blinn-phong | flat").
set(verb_cases "")
set(value_cases "")
set(commands_section "[COMMANDS]\n")
foreach(verb IN LISTS verbs)
  run_help(help ${verb})
  help_section("${help}" "Options" option_lines)
  set(options)
  foreach(line IN LISTS option_lines)
    if(line MATCHES "^  (-[^ ]+)")
      string(REPLACE "," ";" names "${CMAKE_MATCH_1}")
      list(APPEND options ${names})
      set(values "")
      if(line MATCHES "^  [^ ]+ [A-Z]+:{([a-z0-9,-]+)}")  # CLI11's check: --images TEXT:{all,failing}
        string(REPLACE "," " " values "${CMAKE_MATCH_1}")
      elseif(line MATCHES "^  [^ ]+ [^ ].*  +(([a-z0-9-]+ \\| )+[a-z0-9-]+)( |$)")  # help: "a | b | c"
        string(REPLACE " | " " " values "${CMAKE_MATCH_1}")
      endif()
      if(NOT values STREQUAL "")
        foreach(name IN LISTS names)
          string(APPEND value_cases "        ${verb}:${name}) values='${values}' ;;\n")
        endforeach()
      endif()
    endif()
  endforeach()
  if(NOT "--help" IN_LIST options)
    message(FATAL_ERROR "glint ${verb} --help lists no --help option; has CLI11's help format changed?\n${help}")
  endif()
  list(JOIN options " " options_words)
  string(APPEND verb_cases "        ${verb}) opts='${options_words}' ;;\n")

  # roff: backslashes and a leading '.' or '\'' are markup; '-' would render as a hyphen.
  string(REPLACE "\\" "\\e" roff "${help}")
  string(REPLACE "-" "\\-" roff "${roff}")
  string(REGEX REPLACE "(^|\n)([.'])" "\\1\\\\&\\2" roff "${roff}")
  string(REGEX REPLACE "\n+$" "" roff "${roff}")
  string(APPEND commands_section ".SS \"glint ${verb}\"\n.nf\n${roff}\n.fi\n")
endforeach()

list(JOIN verbs "|" verb_pattern)
list(JOIN verbs " " verb_words)
list(JOIN top_options " " top_option_words)
file(WRITE "${OUT}/glint.bash-completion" "# bash completion for glint ${VERSION}, generated from glint --help and each
# verb's --help when glint was built (packaging/cli_docs.cmake).
_glint() {
    local cur=\${COMP_WORDS[COMP_CWORD]} prev=\${COMP_WORDS[COMP_CWORD-1]} verb= opts= values= i
    for ((i = 1; i < COMP_CWORD; i++)); do
        case \${COMP_WORDS[i]} in
            ${verb_pattern}) verb=\${COMP_WORDS[i]}; break ;;
        esac
    done
    if [[ -z \$verb ]]; then
        COMPREPLY=(\$(compgen -W '${verb_words} ${top_option_words}' -- \"\$cur\"))
        return
    fi
    case \$verb:\$prev in
${value_cases}    esac
    if [[ -n \$values ]]; then
        COMPREPLY=(\$(compgen -W \"\$values\" -- \"\$cur\"))
        return
    fi
    case \$verb in
${verb_cases}    esac
    if [[ \$cur == -* ]]; then
        COMPREPLY=(\$(compgen -W \"\$opts\" -- \"\$cur\"))
        return
    fi
    # Shaders, case files, folders: readline's own file names (complete -o default).
    COMPREPLY=()
}
complete -o default -F _glint glint
")

file(WRITE "${OUT}/glint.h2m" "${commands_section}
[SEE ALSO]
Each verb's options are also shown by
.B glint
.I verb
.BR \\-\\-help .
The README, /usr/share/doc/glint/README.md, describes the checks, the accepted
variants, the reports and the Gradescope autograder.
")

if(HELP2MAN)
  # --version-string: help2man would otherwise run glint --version, which asks
  # the GL driver; the page names only the release.
  execute_process(COMMAND "${HELP2MAN}" --no-info --section=1 --version-string=${VERSION}
                          "--name=headless conformance harness for GLSL lighting shaders"
                          "--include=${OUT}/glint.h2m" --output=${OUT}/glint.1 "${GLINT}"
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "help2man failed (${rc}): ${err}")
  endif()
  # gzip -9n: no name or time stamp, so the same page gives the same bytes.
  file(COPY_FILE "${OUT}/glint.1" "${OUT}/glint.1.tmp")
  execute_process(COMMAND gzip -9nf "${OUT}/glint.1.tmp" RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "gzip of the man page failed (${rc})")
  endif()
  file(RENAME "${OUT}/glint.1.tmp.gz" "${OUT}/glint.1.gz")
endif()
