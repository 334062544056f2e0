# Exports a pair's Lambert cases for piglit and checks every file's structure:
# the sections are exactly glint's five, in order (a shader's text opens none),
# and no [vertex data] column names vertexTextureCoordinates, which
# SHADERS/piglit-unused-attribute declares but no stage reads.
#   cmake -DGLINT=... -DOUT=<dir> -DSHADERS=<dir> -DROOT=<repo> -P piglit_export_sections.cmake
file(REMOVE_RECURSE "${OUT}")
execute_process(COMMAND "${GLINT}" export --piglit --task lambert "${SHADERS}/shader.vert" "${SHADERS}/shader.frag"
                        --out "${OUT}" --root "${ROOT}" RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "glint export exited ${rc}: ${o}${e}")
endif()
file(GLOB_RECURSE files "${OUT}/*.shader_test")
list(LENGTH files n)
if(n EQUAL 0)
  message(FATAL_ERROR "glint export wrote no files")
endif()
foreach(f IN LISTS files)
  file(STRINGS "${f}" sections REGEX "^\\[")
  set(expected "[require]" "[vertex shader]" "[fragment shader]" "[vertex data]" "[test]")
  if(NOT "${sections}" STREQUAL "${expected}")
    message(FATAL_ERROR "${f}: sections ${sections}, expected ${expected}")
  endif()
  file(STRINGS "${f}" columns REGEX "/float/")
  if("${columns}" MATCHES "vertexTextureCoordinates")
    message(FATAL_ERROR "${f}: a column the driver has no attribute for: ${columns}")
  endif()
endforeach()
message("${n} files, each with glint's five sections and the driver's attributes only")
