# ShaderLabWeb projects: glint check --task T --project FILE.
#
# The exports of the five reference solutions (current and legacy format, .json
# and .zip) are generated at test time by make_projects.cmake from shaders/, so
# they always carry the shaders they are meant to check; project/generate is
# the fixture every other test here requires. data/ holds the hand-written
# broken ones.

if(NOT DEFINED glint_root_args)
  set(glint_root_args --root "${PROJECT_SOURCE_DIR}")
endif()
set(projects "${CMAKE_CURRENT_BINARY_DIR}/projects")
set(project_data "${CMAKE_CURRENT_SOURCE_DIR}/data")
set(expect_exit_script "${PROJECT_SOURCE_DIR}/tests/expect_exit.cmake")

add_test(NAME project/generate
         COMMAND ${CMAKE_COMMAND} "-DROOT=${PROJECT_SOURCE_DIR}" "-DOUT=${projects}"
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/make_projects.cmake")
set_tests_properties(project/generate PROPERTIES FIXTURES_SETUP glint_projects LABELS project)

# ShaderLabWeb's teapot.obj and sphere.obj, as its public/assets holds them.
set(assets_args)
set(have_assets FALSE)
if(DEFINED GLINT_TEST_MESHES AND IS_DIRECTORY "${GLINT_TEST_MESHES}")
  set(assets_args --assets "${GLINT_TEST_MESHES}")
  set(have_assets TRUE)
endif()

# glint_project_test(NAME CODE [MATCH regex] ARGS...): glint check ARGS, expecting exit CODE.
function(glint_project_test name code)
  cmake_parse_arguments(PARSE_ARGV 2 t "" "MATCH" "")
  set(match_args)
  set(detail)
  if(DEFINED t_MATCH)
    set(match_args "-DMATCH=${t_MATCH}")
    # The regexes read per-case lines and the closing verdict line: the verbose text's (issue 19).
    set(detail --verbose)
  endif()
  add_test(NAME "project/${name}"
           COMMAND ${CMAKE_COMMAND} -DEXPECT=${code} ${match_args} -P "${expect_exit_script}" --
                   $<TARGET_FILE:glint> check ${t_UNPARSED_ARGUMENTS} ${detail} ${glint_root_args} ${glint_mesh_args})
  set_tests_properties("project/${name}" PROPERTIES FIXTURES_REQUIRED glint_projects LABELS project)
endfunction()

# Each reference solution as a student's export passes its task, and its own
# scene (the project's camera, model, light and material) runs as project/<name>.
set(project_mesh_lambert teapot)
set(project_mesh_gouraud sphere)
set(project_mesh_phong cube)
set(project_mesh_blinn-phong quad)
set(project_mesh_flat teapot)
foreach(task IN ITEMS lambert gouraud phong blinn-phong flat)
  foreach(stem IN ITEMS ${task} ${task}-legacy)
    foreach(ext IN ITEMS json zip)
      if(have_assets OR project_mesh_${task} STREQUAL "cube" OR project_mesh_${task} STREQUAL "quad")
        set(match "pass +project/${stem} ")
      else()
        set(match "n/a +project/${stem} ")
      endif()
      glint_project_test(${stem}.${ext} 0 MATCH "${match}" --task ${task} --project "${projects}/${stem}.${ext}"
                         ${assets_args})
    endforeach()
  endforeach()
endforeach()

# An uploaded OBJ is written out and loaded; it needs no --assets.
glint_project_test(uploaded-mesh 0 MATCH "pass +project/lambert-uploaded-mesh "
                   --task lambert --project "${projects}/lambert-uploaded-mesh.json")
glint_project_test(uploaded-mesh-legacy.zip 0 MATCH "pass +project/lambert-uploaded-mesh-legacy "
                   --task lambert --project "${projects}/lambert-uploaded-mesh-legacy.zip")
# ShaderLabWeb's own meshes without --assets: the task's cases run, the project's scene says why it does not.
glint_project_test(no-assets 0 MATCH "not run: the project's mesh is ShaderLabWeb's teapot.obj: say where ShaderLabWeb's public/assets is with --assets DIR"
                   --task lambert --project "${projects}/lambert.json")
glint_project_test(assets-not-a-directory 3 MATCH "--assets /nonexistent-assets: not a directory"
                   --task lambert --project "${projects}/lambert.json" --assets /nonexistent-assets)
# --param reaches the project's scene too.
glint_project_test(param 0 MATCH "pass +project/phong "
                   --task phong --project "${projects}/phong.json" --param shininess=8 --param ka=0.3)

# Struct uniforms nest one state per field ({"value":{"position":{"value":[...]}}}):
# members not named as the contract names them are constants, so every case
# lights the cube from the project's light position and fails ...
glint_project_test(struct-unbound 1 MATCH "the project gives no value for the model's lightPosition"
                   --task phong --project "${projects}/struct-light.json")
# ... and bound by their GLSL names they take each case's scene, and the
# project's values make its own scene.
glint_project_test(struct-bound 0 MATCH "pass +project/struct-light-legacy "
                   --task phong --project "${projects}/struct-light-legacy.zip"
                   --bind "light.position=Light Position" --bind "light.color=Light Color"
                   --bind "material.color=Object Color" --bind material.ka=Ambient --bind material.kd=Diffuse
                   --bind material.ks=Specular --bind material.shininess=Shininess)
# LearnOpenGL's names attached in ShaderLabWeb, lightPos a plain value, the
# coefficients baked in: --bind and --param complete the picture.
glint_project_test(hardcoded-unbound 1 MATCH "gives no value for the model's lightPosition, ka, kd, ks, shininess"
                   --task phong --project "${projects}/hardcoded-phong.json")
glint_project_test(hardcoded-bound 0 MATCH "attached to \"Model/base Pass color\", which glint does not provide.*pass +project/hardcoded-phong-legacy "
                   --task phong --project "${projects}/hardcoded-phong-legacy.zip" --bind "lightPos=Light Position"
                   --param ka=0.1 --param kd=1 --param ks=0.5 --param shininess=32)

# Errors: a shader error points into the embedded source; malformed JSON is an input error.
glint_project_test(shader-error 2 MATCH "syntax-error.json:Model/base.frag:6: error: objectColr: undeclared identifier"
                   --task lambert --project "${project_data}/syntax-error.json")
glint_project_test(malformed-json 3 MATCH "malformed.json:2:16: malformed JSON"
                   --task lambert --project "${project_data}/malformed.json")
glint_project_test(missing-file 3 MATCH "cannot read project file"
                   --task lambert --project "${project_data}/no-such-project.json")
glint_project_test(project-and-shaders 3 MATCH "give either VERT FRAG or --project FILE"
                   --task lambert --project "${projects}/lambert.json" "${PROJECT_SOURCE_DIR}/shaders/lambert.vert"
                   "${PROJECT_SOURCE_DIR}/shaders/lambert.frag")
glint_project_test(no-shaders 3 MATCH "VERT FRAG, or --project FILE" --task lambert)

# The pieces, without GL: project parsing, bindings, the project's case, --param.
if(NOT GLINT_DATA_TESTS_ONLY)
  add_executable(glint_project_tests project_test.cpp)
  target_link_libraries(glint_project_tests PRIVATE glint_core GTest::gtest_main)
  gtest_discover_tests(glint_project_tests
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    PROPERTIES LABELS unit
    DISCOVERY_TIMEOUT 30
  )
endif()
