# cmake -DGLINT=<glint> -DSOURCE=<glint root> -DWORK=<dir> -P sandbox.cmake
# Issue 22, finding 6: Chromium compiles the student's shader, so glint never
# runs it as root (as root it drops it to nobody) and keeps its sandbox where the
# kernel allows, detected: a stand-in Chromium records whom it ran as and with
# which flags; a second one fails as Chromium does without a usable sandbox, and
# the report (text and JSON) must say that the cross-check ran without it.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}/log")
# The stand-in runs as nobody when this runs as root: it must reach its scripts and its log.
file(COPY "${SOURCE}/tests/crosscheck/fake-chromium" DESTINATION "${WORK}"
     FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
execute_process(COMMAND chmod 0777 "${WORK}/log")
set(log "${WORK}/log/chromium.txt")
execute_process(COMMAND id -u OUTPUT_VARIABLE me OUTPUT_STRIP_TRAILING_WHITESPACE)

function(cross_check name fake)
  file(REMOVE "${log}")
  execute_process(COMMAND ${CMAKE_COMMAND} -E env "GLINT_CHROMIUM=${WORK}/fake-chromium/${fake}"
                          "GLINT_FAKE_CHROMIUM_LOG=${log}"
                          "${GLINT}" check --task lambert "${SOURCE}/shaders/lambert.vert" "${SOURCE}/shaders/lambert.frag"
                          --root "${SOURCE}" --cross-check browser --json "${WORK}/${name}.json"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message("${name}: exit ${rc}\n${out}${err}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${name}: the check must pass whatever the cross-check found (exit ${rc})")
  endif()
  if(NOT EXISTS "${log}")
    message(FATAL_ERROR "${name}: the stand-in Chromium did not run")
  endif()
  file(READ "${log}" recorded)
  file(READ "${WORK}/${name}.json" json)
  foreach(v out recorded json)
    set(${v} "${${v}}" PARENT_SCOPE)
  endforeach()
endfunction()

# Whether this kernel lets an unprivileged user make the namespaces Chromium's sandbox needs.
if(me STREQUAL "0")
  execute_process(COMMAND setpriv --reuid=65534 --regid=65534 --clear-groups unshare --user --pid --net true
                  RESULT_VARIABLE userns)
else()
  execute_process(COMMAND unshare --user --pid --net true RESULT_VARIABLE userns)
endif()

cross_check(plain records.sh)
if(me STREQUAL "0" AND NOT recorded MATCHES "uid=65534\n")
  message(FATAL_ERROR "as root, Chromium must run as nobody; it ran as:\n${recorded}")
endif()
if(NOT me STREQUAL "0" AND NOT recorded MATCHES "uid=${me}\n")
  message(FATAL_ERROR "Chromium must run as glint's own user ${me}; it ran as:\n${recorded}")
endif()
if(userns EQUAL 0)
  if(recorded MATCHES "arg=--no-sandbox")
    message(FATAL_ERROR "the kernel allows the sandbox, but Chromium was started with --no-sandbox:\n${recorded}")
  endif()
  if(NOT out MATCHES "Chromium ran as [^\n]*, in its sandbox")
    message(FATAL_ERROR "the cross-check text must say Chromium ran in its sandbox")
  endif()
else()
  message("this kernel gives no user namespaces to an unprivileged user: the sandbox cannot run here")
  if(NOT out MATCHES "WITHOUT its sandbox \\(--no-sandbox\\): the kernel does not let")
    message(FATAL_ERROR "the cross-check text must say why Chromium ran without its sandbox")
  endif()
endif()
if(NOT recorded MATCHES "arg=--enable-unsafe-swiftshader")
  message(FATAL_ERROR "SwiftShader's WebGL needs --enable-unsafe-swiftshader:\n${recorded}")
endif()

cross_check(no-usable-sandbox no-usable-sandbox.sh)
if(NOT recorded MATCHES "arg=--no-sandbox")
  message(FATAL_ERROR "a Chromium without a usable sandbox must be tried again with --no-sandbox:\n${recorded}")
endif()
if(userns EQUAL 0 AND NOT out MATCHES "WITHOUT its sandbox \\(--no-sandbox\\): Chromium's sandbox did not start: [^\n]*No usable sandbox")
  message(FATAL_ERROR "the cross-check text must say Chromium ran without its sandbox, and why")
endif()
string(JSON warnings GET "${json}" shaders 0 warnings)
if(NOT warnings MATCHES "cross-check: Chromium ran as [^\"]* without its sandbox")
  message(FATAL_ERROR "the JSON report must say Chromium ran without its sandbox: ${warnings}")
endif()
