# libFuzzer targets over glint's untrusted-input parsers, built in the
# sanitize preset (clang, ASan + UBSan). Each is registered as a ctest entry
# that fuzzes for GLINT_FUZZ_SECONDS from its seed corpus; a crash, a sanitizer
# report, a leak or an input slower than 10 s fails it, and libFuzzer leaves the
# input as crash-*/timeout-* in the test's work directory.
#   fuzz/fuzz_case_file   case files (TOML)       seeds: cases/, tests/data/
#   fuzz/fuzz_obj_loader  OBJ meshes              seeds: cases/meshes/, fuzz/seeds/obj/
#   fuzz/fuzz_project     projects, .json and .zip seeds: tests/project/data/, fuzz/seeds/project/, generated projects
#   fuzz/fuzz_info_log    info logs, #version     seeds: fuzz/seeds/info_log/, shaders/
#   fuzz/fuzz_bind        --bind specs, every uniform type  seeds: fuzz/seeds/bind/
#   fuzz/fuzz_grade_walk  submission discovery over a built tree with links  seeds: fuzz/seeds/grade_walk/
#   fuzz/fuzz_shader_rewrite  precision promotion and the three.js prelude (line invariants)
#                                                 seeds: fuzz/seeds/shader_rewrite/, shaders/, tests/conventions/
set(GLINT_FUZZ_SECONDS 30 CACHE STRING "seconds each fuzz target runs in ctest")

set(seeds "${CMAKE_CURRENT_SOURCE_DIR}/seeds")
set(fuzz_case_file_seeds "${PROJECT_SOURCE_DIR}/cases" "${PROJECT_SOURCE_DIR}/tests/data")
# (Not the 0.4 MiB teapot: past -max_len it only slows every execution.)
set(fuzz_obj_loader_seeds "${PROJECT_SOURCE_DIR}/cases/meshes" "${seeds}/obj")
set(fuzz_project_seeds "${PROJECT_SOURCE_DIR}/tests/project/data" "${seeds}/project"
    "${PROJECT_BINARY_DIR}/tests/project/projects")  # project/generate writes these
set(fuzz_info_log_seeds "${seeds}/info_log" "${PROJECT_SOURCE_DIR}/shaders")
set(fuzz_bind_seeds "${seeds}/bind")
set(fuzz_grade_walk_seeds "${seeds}/grade_walk")

set(fuzz_shader_rewrite_seeds "${seeds}/shader_rewrite" "${PROJECT_SOURCE_DIR}/shaders"
    "${PROJECT_SOURCE_DIR}/tests/conventions/precision" "${PROJECT_SOURCE_DIR}/tests/conventions/threejs")

foreach(target IN ITEMS fuzz_case_file fuzz_obj_loader fuzz_project fuzz_info_log fuzz_bind fuzz_grade_walk fuzz_shader_rewrite)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE glint_core)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  set(work "${CMAKE_CURRENT_BINARY_DIR}/${target}.work")
  set(existing)
  foreach(dir IN LISTS ${target}_seeds)
    list(APPEND existing "${dir}")
  endforeach()
  # The first directory collects what the run finds; the seed directories are only read.
  add_test(NAME "fuzz/${target}"
           COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:${target}> -DWORK=${work}
                   -DSECONDS=${GLINT_FUZZ_SECONDS} "-DSEEDS=${existing}"
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake")
  set_tests_properties("fuzz/${target}" PROPERTIES LABELS fuzz TIMEOUT 300)
endforeach()
set_tests_properties(fuzz/fuzz_project PROPERTIES FIXTURES_REQUIRED glint_projects)
