# cmake -DBUILD_DIR=<build tree> -DWORK=<dir> -P staged_check.cmake
# Installs into WORK/prefix, copies the installed Lambert solution into
# WORK/elsewhere and runs the installed glint there with no --root and no
# $GLINT_ROOT: it must find WORK/prefix/share/glint and PASS. Then the prefix
# is moved and the check repeated: the data is found relative to the executable.
file(REMOVE_RECURSE "${WORK}")
set(prefix "${WORK}/prefix")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc}):\n${out}${err}")
endif()
foreach(f bin/glint share/glint/cases/lambert/sphere-point.toml share/glint/shaders/lambert.vert
          share/glint/references/lambert/sphere-point.png)
  if(NOT EXISTS "${prefix}/${f}")
    message(FATAL_ERROR "the install lacks ${prefix}/${f}")
  endif()
endforeach()

set(elsewhere "${WORK}/elsewhere")
file(MAKE_DIRECTORY "${elsewhere}")
file(COPY "${prefix}/share/glint/shaders/lambert.vert" "${prefix}/share/glint/shaders/lambert.frag"
     DESTINATION "${elsewhere}")

function(installed_check glint_prefix)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=GLINT_ROOT --unset=GLINT_MESHES
                          "${glint_prefix}/bin/glint" --version
                  WORKING_DIRECTORY "${elsewhere}" RESULT_VARIABLE rc OUTPUT_VARIABLE version ERROR_VARIABLE err)
  message("${version}")
  if(NOT rc EQUAL 0 OR NOT version MATCHES "glint [0-9]+\\.[0-9]+\\.[0-9]+")
    message(FATAL_ERROR "glint --version exited ${rc}:\n${version}${err}")
  endif()
  if(NOT version MATCHES "glslang [0-9]+\\.[0-9]+" OR NOT version MATCHES "driver: [^\n]*Mesa")
    message(FATAL_ERROR "glint --version does not name glslang and the Mesa driver:\n${version}")
  endif()
  if(NOT version MATCHES "data: ${glint_prefix}/share/glint")
    message(FATAL_ERROR "the installed glint does not use its own share/glint (${glint_prefix}):\n${version}")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=GLINT_ROOT --unset=GLINT_MESHES
                          "${glint_prefix}/bin/glint" check --task lambert lambert.vert lambert.frag --timeout 120
                  WORKING_DIRECTORY "${elsewhere}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT out MATCHES "PASS")
    message(FATAL_ERROR "installed glint check exited ${rc}, expected 0 and PASS:\n${out}${err}")
  endif()
  message("installed glint under ${glint_prefix}: check PASS")
endfunction()

installed_check("${prefix}")
file(RENAME "${prefix}" "${WORK}/moved")
installed_check("${WORK}/moved")
