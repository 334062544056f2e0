# installed_check(<prefix> <elsewhere>): the glint under <prefix>/bin, run from
# <elsewhere> with no --root and no $GLINT_ROOT, says its version, names
# glslang and the Mesa driver, uses <prefix>/share/glint, and passes the
# bundled Lambert solution (copied into <elsewhere> by the caller).
function(installed_check glint_prefix elsewhere)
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
