# glint export --piglit: piglit's shader_runner (Debian's piglit package) runs
# the exported files as an independent check of glint's GL path. The reference
# solutions' exports must pass; a buggy shader's must fail, and piglit must
# never fail a case glint passes.
find_program(GLINT_PIGLIT_RUNNER shader_runner_gles3
             PATHS /usr/lib/x86_64-linux-gnu/piglit/bin /usr/lib/piglit/bin NO_DEFAULT_PATH)
if(NOT GLINT_PIGLIT_RUNNER)
  message(STATUS "glint: piglit's shader_runner_gles3 not found (apt-get install piglit); tests/piglit not registered")
  return()
endif()
if(NOT DEFINED glint_mesh_args)
  set(glint_mesh_args)
endif()
function(glint_piglit_test name task)
  add_test(NAME "piglit/${name}"
           COMMAND ${CMAKE_COMMAND} -DGLINT=$<TARGET_FILE:glint> -DRUNNER=${GLINT_PIGLIT_RUNNER} -DTASK=${task}
                   -DROOT=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/${name} "-DMESH_ARGS=${glint_mesh_args}"
                   ${ARGN} -P ${CMAKE_CURRENT_SOURCE_DIR}/piglit_agrees.cmake)
  set_tests_properties("piglit/${name}" PROPERTIES LABELS piglit)
endfunction()
foreach(task IN ITEMS lambert gouraud phong blinn-phong flat)
  glint_piglit_test(${task}-solution ${task})
endforeach()
set(corpus "${PROJECT_SOURCE_DIR}/tests/corpus")
glint_piglit_test(phong-normal-object-space phong -DSHADERS=${corpus}/phong/buggy/normal-object-space)
glint_piglit_test(lambert-normal-not-renormalised lambert -DSHADERS=${corpus}/lambert/buggy/normal-not-renormalised)
# Issue 22: a shader's #define continuation cannot open a [require] section
# (every case would skip); an attribute only the driver drops is no column.
set(hostile "${PROJECT_SOURCE_DIR}/tests/reliability/data")
glint_piglit_test(lambert-injects-require lambert -DSHADERS=${hostile}/piglit-inject)
glint_piglit_test(lambert-unused-attribute lambert -DSHADERS=${hostile}/piglit-unused-attribute -DCORRECT=ON)
# Issue 24 item 3: an attribute bound to a semantic or a constant is a vertex-data
# column repeating its value; piglit must agree with glint's glVertexAttrib4f.
glint_piglit_test(lambert-vertex-colour-attribute lambert
                  -DSHADERS=${corpus}/lambert/valid/vertex-colour-attribute-object-color -DCORRECT=ON
                  "-DBINDS=aColor=Object Color")
glint_piglit_test(phong-vertex-colour-attribute-white phong
                  -DSHADERS=${corpus}/phong/buggy/vertex-colour-attribute-constant-white "-DBINDS=aColor=1,1,1")
