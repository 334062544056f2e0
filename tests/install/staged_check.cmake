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

include("${CMAKE_CURRENT_LIST_DIR}/installed_check.cmake")

installed_check("${prefix}" "${elsewhere}")
file(RENAME "${prefix}" "${WORK}/moved")
installed_check("${WORK}/moved" "${elsewhere}")
