# Data-driven tests: every case file, every shader of the corpora, and the CLI's
# contract (exit codes, error messages).

set(GLINT_TEST_MESHES "${PROJECT_SOURCE_DIR}/../shared/meshes" CACHE PATH
    "OBJ meshes for the cases that name one (ShaderLabWeb's teapot and sphere)")
set(glint_mesh_args)
if(IS_DIRECTORY "${GLINT_TEST_MESHES}")
  set(glint_mesh_args --meshes "${GLINT_TEST_MESHES}")
else()
  message(STATUS "glint: ${GLINT_TEST_MESHES} not found; OBJ cases will be reported not applicable")
endif()
set(glint_root_args --root "${PROJECT_SOURCE_DIR}")
set(expect_exit ${CMAKE_COMMAND} -P "${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake" --)

# 1. Each case: its task's reference shader against the CPU reference, and the
#    CPU reference against the expected image in references/.
file(GLOB_RECURSE glint_case_files CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/cases/*.toml")
foreach(case_file IN LISTS glint_case_files)
  file(RELATIVE_PATH rel "${PROJECT_SOURCE_DIR}/cases" "${case_file}")
  string(REGEX REPLACE "\\.toml$" "" name "${rel}")
  add_test(NAME "case/${name}" COMMAND glint run "${case_file}" ${glint_root_args} ${glint_mesh_args})
endforeach()

# 2. Shader corpora: tests/corpus/<task>/{valid,buggy,broken,hostile}/<name>/shader.{vert,frag},
#    optional args.txt (one extra argument per line). valid must pass (exit 0),
#    buggy must fail (1), broken must be rejected (2), hostile (endless loops,
#    huge allocations) must end as a verdict within its time limit (1).
file(GLOB glint_corpus_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/corpus/*/*/*")
foreach(dir IN LISTS glint_corpus_dirs)
  if(NOT IS_DIRECTORY "${dir}")
    continue()
  endif()
  file(RELATIVE_PATH rel "${CMAKE_CURRENT_SOURCE_DIR}/corpus" "${dir}")
  string(REPLACE "/" ";" parts "${rel}")
  list(GET parts 0 task)
  list(GET parts 1 category)
  if(category STREQUAL "valid")
    set(code 0)
  elseif(category STREQUAL "buggy")
    set(code 1)
  elseif(category STREQUAL "broken")
    set(code 2)
  elseif(category STREQUAL "hostile")
    set(code 1)
  else()
    message(FATAL_ERROR "corpus category must be valid, buggy or broken: ${dir}")
  endif()
  set(extra)
  if(EXISTS "${dir}/args.txt")
    file(STRINGS "${dir}/args.txt" extra)
  endif()
  # buggy/<name>/diagnosis.txt: the mistake glint must name (where it is unambiguous);
  # fails.txt: cases (one per line) that must fail, e.g. the stiff cases that
  # exercise a mistake only extreme regimes show.
  set(diagnosis_args)
  string(REPLACE "/" "_" json_name "${rel}")
  set(json "${CMAKE_CURRENT_BINARY_DIR}/corpus-reports/${json_name}.json")
  if(EXISTS "${dir}/diagnosis.txt")
    file(STRINGS "${dir}/diagnosis.txt" mistake LIMIT_COUNT 1)
    list(APPEND diagnosis_args "-DDIAGNOSIS=${mistake}")
  endif()
  if(EXISTS "${dir}/fails.txt")
    file(STRINGS "${dir}/fails.txt" must_fail)
    string(REPLACE ";" "," must_fail "${must_fail}")
    list(APPEND diagnosis_args "-DFAILS=${must_fail}")
  endif()
  if(diagnosis_args)
    list(APPEND diagnosis_args "-DJSON=${json}")
    list(APPEND extra --json "${json}")
  endif()
  set(match_args)
  if(category STREQUAL "hostile")
    # The verdict must name what happened, and the harness must come back on its own.
    set(match_args "-DMATCH=(TIMEOUT|CRASH|FAIL)")
    list(APPEND extra --timeout 4)
  endif()
  add_test(NAME "corpus/${rel}"
           COMMAND ${CMAKE_COMMAND} -DEXPECT=${code} ${diagnosis_args} ${match_args}
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake" --
                   $<TARGET_FILE:glint> check --task ${task} "${dir}/shader.vert" "${dir}/shader.frag"
                   ${extra} ${glint_root_args} ${glint_mesh_args})
endforeach()

# 3. The CLI's contract.
function(glint_cli_test name code match)
  add_test(NAME "cli/${name}"
           COMMAND ${CMAKE_COMMAND} -DEXPECT=${code} "-DMATCH=${match}"
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake" -- $<TARGET_FILE:glint> ${ARGN})
endfunction()
set(data "${CMAKE_CURRENT_SOURCE_DIR}/data")
glint_cli_test(help 0 "check.*run.*bless" --help)
glint_cli_test(check-help 0 "--bind" check --help)
glint_cli_test(no-verb 3 "" )
glint_cli_test(unknown-task 3 "not one of" check --task toon ${PROJECT_SOURCE_DIR}/shaders/lambert.vert
               ${PROJECT_SOURCE_DIR}/shaders/lambert.frag ${glint_root_args})
glint_cli_test(missing-shader 3 "cannot read shader file" check --task lambert /nonexistent.vert /nonexistent.frag
               ${glint_root_args})
glint_cli_test(malformed-case 3 "bad-syntax.toml:4:" run "${data}/bad-syntax.toml" ${glint_root_args})
glint_cli_test(unknown-key 3 "unknown-key.toml:9: unknown key camera.postion" run "${data}/unknown-key.toml" ${glint_root_args})
glint_cli_test(unused-parameter 3 "lambert-with-ks.toml:11: material.ks: task lambert does not use it"
               run "${data}/lambert-with-ks.toml" ${glint_root_args})
glint_cli_test(unbound-uniform 3 "active uniform vec3 tint has no binding; use --bind tint=SEMANTIC"
               check --task lambert "${data}/tinted.vert" "${data}/tinted.frag" ${glint_root_args})
glint_cli_test(bound-uniform 0 "verdict: PASS"
               check --task lambert "${data}/tinted.vert" "${data}/tinted.frag" --bind tint=1,1,1 ${glint_root_args})
glint_cli_test(syntax-error-points-at-line 2 "shader.frag:22: error: syntax error"
               check --task lambert "${CMAKE_CURRENT_SOURCE_DIR}/corpus/lambert/broken/syntax-error/shader.vert"
               "${CMAKE_CURRENT_SOURCE_DIR}/corpus/lambert/broken/syntax-error/shader.frag" ${glint_root_args})
glint_cli_test(driver-link-error 2 "fragmentTint' has no matching output"
               check --task lambert "${CMAKE_CURRENT_SOURCE_DIR}/corpus/lambert/broken/unwritten-varying/shader.vert"
               "${CMAKE_CURRENT_SOURCE_DIR}/corpus/lambert/broken/unwritten-varying/shader.frag" ${glint_root_args})
glint_cli_test(accounting-table 0 "case +verdict +max LSB +RMSE LSB +failing +GL ms +ref ms +total ms"
               check --task lambert ${PROJECT_SOURCE_DIR}/shaders/lambert.vert ${PROJECT_SOURCE_DIR}/shaders/lambert.frag
               --repeat 3 ${glint_root_args})
glint_cli_test(repeat-rejects-zero 3 "repeat" check --task lambert ${PROJECT_SOURCE_DIR}/shaders/lambert.vert
               ${PROJECT_SOURCE_DIR}/shaders/lambert.frag --repeat 0 ${glint_root_args})
glint_cli_test(stability-table 0 "phong/stiff/shininess-0 +pass +0 +[0-9]+ .*pow\\(x, y\\)"
               stability ${PROJECT_SOURCE_DIR}/cases/phong/stiff ${glint_root_args})

# 4. A sample for the sanitize preset (ASan + UBSan), small enough for CI:
#    a case per model family, a valid, a buggy and a broken shader, a hostile one.
set(glint_sanitize_sample
  case/lambert/sphere-point case/phong/sphere-fine case/lambert/teapot-shaderlabweb-default
  corpus/lambert/valid/glsl-es-100 corpus/lambert/valid/desktop-glsl-330
  corpus/phong/buggy/light-reversed corpus/lambert/broken/syntax-error
  corpus/lambert/hostile/endless-loop
  cli/unbound-uniform cli/malformed-case)
set_property(TEST ${glint_sanitize_sample} APPEND PROPERTY LABELS sanitize-sample)
